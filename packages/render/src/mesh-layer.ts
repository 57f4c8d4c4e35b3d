/**
 * Triangle meshes (packages/codec's mesh message) drawn with the spheres in the same depth
 * buffer, forward-lit or into the G-buffer. Upload is the decoded views as they are: the
 * 16-byte vertex block goes to one ARRAY_BUFFER (attribute pointers per MESH_VERTEX_LAYOUT) and
 * the indices to an ELEMENT_ARRAY_BUFFER; no JavaScript touches a vertex.
 */
import meshVert from '../../../shaders/mesh.vert?raw';
import meshFrag from '../../../shaders/mesh.frag?raw';
import { MESH_VERTEX_LAYOUT, type MeshMessage } from '@vizstream/codec';
import type { ViewState } from './scene-renderer.ts';
import type { ProgramCache } from './shader-source.ts';

interface UploadedMesh {
  vao: WebGLVertexArrayObject;
  vertices: WebGLBuffer;
  indices: WebGLBuffer | null;
  /** gl.UNSIGNED_SHORT / gl.UNSIGNED_INT for drawElements, 0 for drawArrays. */
  indexType: number;
  count: number;
  mode: number;
  bboxMin: [number, number, number];
  extent: [number, number, number];
}

const GL_TYPE = { UNSIGNED_SHORT: 0x1403, UNSIGNED_BYTE: 0x1401, SHORT: 0x1402 } as const;

export class MeshLayer {
  private meshes: UploadedMesh[] = [];

  constructor(private readonly gl: WebGL2RenderingContext, private readonly programs: ProgramCache) {}

  get count(): number {
    return this.meshes.length;
  }

  /** Replace the meshes (an empty list removes them). */
  set(list: readonly MeshMessage[]): void {
    this.clear();
    const gl = this.gl;
    const L = MESH_VERTEX_LAYOUT;
    for (const m of list) {
      const vao = gl.createVertexArray()!;
      gl.bindVertexArray(vao);
      const vertices = gl.createBuffer()!;
      gl.bindBuffer(gl.ARRAY_BUFFER, vertices);
      gl.bufferData(gl.ARRAY_BUFFER, m.vertices, gl.STATIC_DRAW);
      const attrs = [L.position, L.color, L.normal];
      attrs.forEach((a, loc) => {
        gl.enableVertexAttribArray(loc);
        gl.vertexAttribPointer(loc, a.size, GL_TYPE[a.type], a.normalized, L.stride, a.offset);
      });
      let indices: WebGLBuffer | null = null;
      let indexType = 0;
      if (m.indices) {
        indices = gl.createBuffer()!;
        gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indices);
        gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, m.indices, gl.STATIC_DRAW);
        indexType = m.indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
      }
      gl.bindVertexArray(null);
      gl.bindBuffer(gl.ARRAY_BUFFER, null);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, null);
      this.meshes.push({
        vao, vertices, indices, indexType,
        count: m.indices ? m.indices.length : m.vertexCount,
        mode: m.mode,
        bboxMin: [...m.bboxMin],
        extent: [m.bboxMax[0] - m.bboxMin[0], m.bboxMax[1] - m.bboxMin[1], m.bboxMax[2] - m.bboxMin[2]],
      });
    }
  }

  /** Draw every mesh into the bound framebuffer (depth test on, as the spheres). */
  draw(view: ViewState, deferred: boolean): void {
    if (this.meshes.length === 0) return;
    const gl = this.gl;
    const p = this.programs.get('mesh.vert', meshVert, 'mesh.frag', meshFrag, { PERSPECTIVE: view.perspective, DEFERRED: deferred });
    gl.useProgram(p.program);
    gl.uniformMatrix4fv(p.u('uModelView'), false, view.view);
    gl.uniformMatrix4fv(p.u('uProjection'), false, view.projection);
    gl.uniform3fv(p.u('uLightDir'), view.lightDirView);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.disable(gl.CULL_FACE);
    for (const m of this.meshes) {
      gl.uniform3fv(p.u('uBboxMin'), m.bboxMin);
      gl.uniform3fv(p.u('uBboxExtent'), m.extent);
      gl.bindVertexArray(m.vao);
      if (m.indices) gl.drawElements(m.mode, m.count, m.indexType, 0);
      else gl.drawArrays(m.mode, 0, m.count);
    }
    gl.bindVertexArray(null);
  }

  clear(): void {
    const gl = this.gl;
    for (const m of this.meshes) {
      gl.deleteVertexArray(m.vao);
      gl.deleteBuffer(m.vertices);
      if (m.indices) gl.deleteBuffer(m.indices);
    }
    this.meshes = [];
  }
}
