#version 120
// Phong reflection in eye space with the fixed-function light and material
// (gl_LightSource[0], gl_FrontMaterial), written to gl_FragColor.
varying vec3 eyePosition;
varying vec3 eyeNormal;

void main() {
  vec3 N = normalize(eyeNormal);
  vec3 L = normalize(gl_LightSource[0].position.xyz - eyePosition);
  vec3 V = normalize(-eyePosition);
  vec3 R = reflect(-L, N);
  float diffuse = max(dot(N, L), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(R, V), 0.0), gl_FrontMaterial.shininess) : 0.0;
  vec3 colour = gl_FrontMaterial.ambient.rgb * gl_LightSource[0].ambient.rgb +
                diffuse * gl_FrontMaterial.diffuse.rgb * gl_LightSource[0].diffuse.rgb +
                specular * gl_FrontMaterial.specular.rgb * gl_LightSource[0].specular.rgb;
  gl_FragColor = vec4(colour, 1.0);
}
