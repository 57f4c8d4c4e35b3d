// Blinn-Phong shading shared by every sphere renderer (impostor, grid, grid-webgl1, polygon),
// so that their images agree. All vectors in one space (view or world), normalized;
// l points towards the light, v towards the eye. GLSL ES 1.00 and 3.00 compatible.
const float LIGHT_AMBIENT = 0.22;
const float LIGHT_DIFFUSE = 0.78;
const float LIGHT_SPECULAR = 0.35;
const float LIGHT_SHININESS = 48.0;

vec3 blinnPhong(vec3 base, vec3 n, vec3 v, vec3 l) {
  float diffuse = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), LIGHT_SHININESS) : 0.0;
  return base * (LIGHT_AMBIENT + LIGHT_DIFFUSE * diffuse) + vec3(LIGHT_SPECULAR * specular);
}
