// Types for the test suite's type check (jsconfig.tests.json): what the pages and probes put on
// window for the tests, and what the browser suite's global set-up provides.
export {};

declare global {
  interface Window {
    /** The page host's state for tests and capture (src/app/page.js). */
    __lab: any;
    /** The WebGL witness (tests/support/glTrace.js), when a test installs it. */
    __glTrace: any;
    /** tests/probe/*.js */
    renderTeapot: any;
    runProbe: any;
    probeReady: boolean;
    runBench: any;
    runAdaptiveBench: any;
    runDenseBench: any;
    runPatchNormalBench: any;
    benchReady: boolean;
    runGpgpu: any;
    runUserUniform: any;
    runMutatedFeatures: any;
    runFeedback: any;
    gpgpuReady: boolean;
  }
}

declare module 'vitest' {
  export interface ProvidedContext {
    wsEndpoint: string;
    baseUrl: string;
    renderer: { name: string; string: string };
  }
}
