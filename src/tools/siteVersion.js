/**
 * The site's version as a submission names it: package.json's version and, where the build runs
 * in a git clone, the commit's short hash ("0.1.0+1a2b3c4"). Node only (vite.config.js, the grader).
 */
import { readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';

export function siteVersion() {
  const root = new URL('../../', import.meta.url);
  const { version } = JSON.parse(readFileSync(new URL('package.json', root), 'utf8'));
  try {
    const sha = execFileSync('git', ['rev-parse', '--short', 'HEAD'], {
      cwd: root,
      stdio: ['ignore', 'pipe', 'ignore'],
    })
      .toString()
      .trim();
    return sha ? `${version}+${sha}` : version;
  } catch {
    return version;
  }
}
