#version 450
// One triangle over the whole viewport; the scissor limits it to the proxy's screen rectangle and the
// fragment stage decides coverage analytically (rays against the window quad or the box).
void main() {
    vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
