// fullscreen.vert.glsl — a 2 × 2 plane drawn over the whole target (render-to-texture passes):
// clip-space position from the plane's xy, vUv = the plane's uv (0, 0 at the first texel row).
varying vec2 vUv;
void main() {
	vUv = uv;
	gl_Position = vec4( position.xy, 0.0, 1.0 );
}
