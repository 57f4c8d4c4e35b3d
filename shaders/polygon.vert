// Polygon baseline (three.js ShaderMaterial, GLSL3): three prepends its prefix declaring
// position, normal, modelViewMatrix, projectionMatrix and instanceMatrix. Each instance matrix
// is operator · translate(atom) · scale(radius), so normals need only the rotation part.
in vec4 instanceRGBA; // u8 normalized

out vec3 vNormal;
out vec3 vViewPos;
out vec3 vColor;

void main() {
  vec4 mv = modelViewMatrix * (instanceMatrix * vec4(position, 1.0));
  vViewPos = mv.xyz;
  vNormal = mat3(modelViewMatrix) * (mat3(instanceMatrix) * normal);
  vColor = instanceRGBA.rgb;
  gl_Position = projectionMatrix * mv;
}
