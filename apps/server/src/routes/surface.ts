/**
 * `GET /api/structures/<id>/surface?select=&spacing=&iso=&sigma=&color=&index=`: the mesh message
 * of a selection's Gaussian surface (application/octet-stream), with timing headers and an ETag.
 * Errors: 400 bad parameter or selection (the message names the position and what was expected),
 * 404 unknown id, 413 grid over the cell limit, 422 empty selection or unparsable file.
 */
import type { Request, Response } from 'express';
import { matchesEtag } from '../etag.ts';
import { HttpError } from '../http-error.ts';
import type { Library } from '../library.ts';
import { parseSurfaceQuery } from '../surface-query.ts';

/** The decoded id when the path (below /api/structures) ends in `/surface`, else null. */
export function parseSurfacePath(rawPath: string): string | null {
  const raw = rawPath.replace(/^\/+/, '');
  const parts = raw.split('/');
  if (parts.length < 2 || parts[parts.length - 1] !== 'surface') return null;
  parts.pop();
  try {
    return parts.map((p) => decodeURIComponent(p)).join('/');
  } catch {
    throw new HttpError(400, 'malformed percent-encoding in structure id');
  }
}

const EXPOSED = [
  'ETag',
  'X-Vizstream-Parse-Ms',
  'X-Vizstream-Select-Ms',
  'X-Vizstream-Density-Ms',
  'X-Vizstream-March-Ms',
  'X-Vizstream-Color-Ms',
  'X-Vizstream-Encode-Ms',
  'X-Vizstream-Build-Ms',
  'X-Vizstream-Atoms',
  'X-Vizstream-Vertices',
  'X-Vizstream-Triangles',
  'X-Vizstream-Grid',
  'X-Vizstream-Cache',
].join(', ');

export async function sendSurface(library: Library, id: string, req: Request, res: Response): Promise<void> {
  const query = parseSurfaceQuery(req.query as Record<string, unknown>);
  const source = await library.source(id);
  const etag = library.surfaces.etag(source, query);
  res.set('ETag', etag);
  res.set('Cache-Control', 'no-cache');
  if (matchesEtag(req.get('if-none-match'), etag)) {
    res.status(304).end();
    return;
  }
  let s;
  try {
    s = await library.surfaces.surface(source, query);
  } catch (err) {
    res.removeHeader('ETag');
    throw err;
  }
  res.set({
    'Content-Type': 'application/octet-stream',
    'Content-Length': String(s.bytes.byteLength),
    'X-Vizstream-Parse-Ms': s.parseMs.toFixed(2),
    'X-Vizstream-Select-Ms': s.selectMs.toFixed(2),
    'X-Vizstream-Density-Ms': s.densityMs.toFixed(2),
    'X-Vizstream-March-Ms': s.marchMs.toFixed(2),
    'X-Vizstream-Color-Ms': s.colorMs.toFixed(2),
    'X-Vizstream-Encode-Ms': s.encodeMs.toFixed(2),
    'X-Vizstream-Build-Ms': s.buildMs.toFixed(2),
    'X-Vizstream-Atoms': String(s.atoms),
    'X-Vizstream-Vertices': String(s.vertices),
    'X-Vizstream-Triangles': String(s.triangles),
    'X-Vizstream-Grid': s.grid.join('x'),
    'X-Vizstream-Cache': s.cached ? 'hit' : 'miss',
    'Access-Control-Expose-Headers': EXPOSED,
  });
  res.end(req.method === 'HEAD' ? undefined : Buffer.from(s.bytes.buffer, s.bytes.byteOffset, s.bytes.byteLength));
}
