/**
 * Off-screen targets of the deferred pipeline: the G-buffer (albedo RGBA8 + normal/linear depth
 * RGBA16F as two colour attachments written in one draw, a DEPTH_COMPONENT24 depth texture that
 * overlays such as the volume ray marcher sample) and the RGBA8 screen-space targets (AO, blur
 * ping-pong, edges); and the forward target of a phong frame with an overlay (RGBA8 colour +
 * depth texture). Recreated on resize only.
 */
export interface ColorTarget {
  texture: WebGLTexture;
  framebuffer: WebGLFramebuffer;
}

export interface GBuffer {
  framebuffer: WebGLFramebuffer;
  albedo: WebGLTexture;
  normalDepth: WebGLTexture;
  /** DEPTH_COMPONENT24 texture (window depth of the opaque geometry). */
  depth: WebGLTexture;
}

/** Colour + depth texture: the opaque pass of a phong frame that an overlay composites over. */
export interface OpaqueTarget {
  framebuffer: WebGLFramebuffer;
  color: WebGLTexture;
  depth: WebGLTexture;
  width: number;
  height: number;
}

/** Float colour attachments need EXT_color_buffer_float on WebGL2; without it the deferred modes fall back to forward shading. */
export function floatTargetsSupported(gl: WebGL2RenderingContext): boolean {
  return gl.getExtension('EXT_color_buffer_float') !== null;
}

function texture2D(gl: WebGL2RenderingContext, internal: number, w: number, h: number): WebGLTexture {
  const t = gl.createTexture()!;
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.texStorage2D(gl.TEXTURE_2D, 1, internal, w, h);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  return t;
}

function checkComplete(gl: WebGL2RenderingContext, what: string): void {
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) throw new Error(`${what} framebuffer incomplete (0x${status.toString(16)})`);
}

export function createGBuffer(gl: WebGL2RenderingContext, w: number, h: number): GBuffer {
  const albedo = texture2D(gl, gl.RGBA8, w, h);
  const normalDepth = texture2D(gl, gl.RGBA16F, w, h);
  const depth = texture2D(gl, gl.DEPTH_COMPONENT24, w, h);
  const framebuffer = gl.createFramebuffer()!;
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, albedo, 0);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.TEXTURE_2D, normalDepth, 0);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, depth, 0);
  gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1]);
  checkComplete(gl, 'G-buffer');
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return { framebuffer, albedo, normalDepth, depth };
}

export function createOpaqueTarget(gl: WebGL2RenderingContext, w: number, h: number): OpaqueTarget {
  const color = texture2D(gl, gl.RGBA8, w, h);
  const depth = texture2D(gl, gl.DEPTH_COMPONENT24, w, h);
  const framebuffer = gl.createFramebuffer()!;
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, color, 0);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, depth, 0);
  checkComplete(gl, 'opaque');
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return { framebuffer, color, depth, width: w, height: h };
}

export function deleteOpaqueTarget(gl: WebGL2RenderingContext, t: OpaqueTarget): void {
  gl.deleteFramebuffer(t.framebuffer);
  gl.deleteTexture(t.color);
  gl.deleteTexture(t.depth);
}

export function createColorTarget(gl: WebGL2RenderingContext, w: number, h: number): ColorTarget {
  const texture = texture2D(gl, gl.RGBA8, w, h);
  const framebuffer = gl.createFramebuffer()!;
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  checkComplete(gl, 'screen-space');
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return { texture, framebuffer };
}

export function deleteGBuffer(gl: WebGL2RenderingContext, g: GBuffer): void {
  gl.deleteFramebuffer(g.framebuffer);
  gl.deleteTexture(g.albedo);
  gl.deleteTexture(g.normalDepth);
  gl.deleteTexture(g.depth);
}

export function deleteColorTarget(gl: WebGL2RenderingContext, t: ColorTarget): void {
  gl.deleteFramebuffer(t.framebuffer);
  gl.deleteTexture(t.texture);
}

/** The 4×4 RGBA8 rotation-noise texture, repeating. */
export function createNoiseTexture(gl: WebGL2RenderingContext, texels: Uint8Array): WebGLTexture {
  const t = gl.createTexture()!;
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 4, 4, 0, gl.RGBA, gl.UNSIGNED_BYTE, texels);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return t;
}
