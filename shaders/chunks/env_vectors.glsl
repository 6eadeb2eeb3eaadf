// The reflected and refracted directions and the Fresnel factor at surface point p with normal n
// (any length) seen from `origin`, for indices (n1, n2). Zero vectors are guarded: a zero normal
// faces the eye; a refraction past the critical angle (refract gives 0) is total reflection.
void envVectors(vec3 p, vec3 n, vec3 origin, vec2 indices, out vec3 R, out vec3 T, out float F)
{
  vec3 d = p - origin;
  vec3 I = dot(d, d) > 1e-12 ? normalize(d) : vec3(0.0, 0.0, -1.0);
  vec3 N = dot(n, n) > 1e-12 ? normalize(n) : -I;
  float ci = -dot(I, N);
  if (ci < 0.0) {  // the far side of a surface (a back face): the normal turned towards the eye
    N = -N;
    ci = -ci;
  }
  R = reflect(I, N);
  T = refract(I, N, indices.x / indices.y);
#ifdef FRESNEL_EXACT
  F = fresnelExact(ci, indices.x, indices.y);
#else
  F = fresnelSchlick(ci, indices.x, indices.y);
#endif
  if (dot(T, T) == 0.0) {
    T = R;
    F = 1.0;
  }
}
