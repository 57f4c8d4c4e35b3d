/**
 * `/api/structures` routes. Ids may contain `/` (relative paths), sent either literally or as
 * `%2F`, so the path is split and decoded here rather than by a `:id` pattern:
 *
 *   GET /api/structures            -> listing
 *   GET /api/structures/<id>/info  -> summary JSON
 *   GET /api/structures/<id>?...   -> molecule message (application/octet-stream)
 *   GET /api/structures/<id>/surface?select=...&spacing=... -> mesh message (routes/surface.ts)
 *
 * `info` and `surface` can never be structure file names (those need an extension), so the suffixes
 * are unambiguous.
 */
import { Router, type Request, type Response } from 'express';
import { HttpError } from '../http-error.ts';
import type { Library } from '../library.ts';
import { matchesEtag } from '../etag.ts';
import { parsePayloadQuery } from '../query.ts';
import { parseSurfacePath, sendSurface } from './surface.ts';

/** Decoded id and whether `/info` was asked, from the path below `/api/structures`. */
export function parseStructurePath(rawPath: string): { id: string; info: boolean } | null {
  const raw = rawPath.replace(/^\/+/, '');
  if (raw === '') return null;
  const parts = raw.split('/');
  let info = false;
  if (parts.length > 1 && parts[parts.length - 1] === 'info') {
    info = true;
    parts.pop();
  } else if (parts.length > 1 && parts[parts.length - 1] === '') {
    parts.pop(); // trailing slash
  }
  let decoded: string[];
  try {
    decoded = parts.map((p) => decodeURIComponent(p));
  } catch {
    throw new HttpError(400, 'malformed percent-encoding in structure id');
  }
  return { id: decoded.join('/'), info };
}

export function structuresRouter(library: Library): Router {
  const router = Router();
  router.use(async (req: Request, res: Response) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.set('Allow', 'GET, HEAD');
      throw new HttpError(405, `${req.method} is not allowed on ${req.baseUrl}`);
    }
    const surfaceId = parseSurfacePath(req.path);
    if (surfaceId !== null) {
      await sendSurface(library, surfaceId, req, res);
      return;
    }
    const target = parseStructurePath(req.path);
    if (target === null) {
      res.json(await library.list());
      return;
    }
    if (target.info) {
      res.json(await library.info(target.id));
      return;
    }
    const query = parsePayloadQuery(req.query as Record<string, unknown>);
    const source = await library.source(target.id);
    const etag = library.etag(source, query);
    res.set('ETag', etag);
    res.set('Cache-Control', 'no-cache');
    if (matchesEtag(req.get('if-none-match'), etag)) {
      res.status(304).end();
      return;
    }
    const p = await library.payload(source, query);
    res.set({
      'Content-Type': 'application/octet-stream',
      'Content-Length': String(p.bytes.byteLength),
      'X-Vizstream-Parse-Ms': p.parseMs.toFixed(2),
      'X-Vizstream-Preprocess-Ms': p.preprocessMs.toFixed(2),
      'X-Vizstream-Build-Ms': p.buildMs.toFixed(2),
      'X-Vizstream-Atoms': String(p.atoms),
      'X-Vizstream-Payload-Atoms': String(p.payloadAtoms),
      'X-Vizstream-Assembly': p.assembly,
      'X-Vizstream-Cache': p.cached ? 'hit' : 'miss',
      'Access-Control-Expose-Headers':
        'ETag, X-Vizstream-Parse-Ms, X-Vizstream-Preprocess-Ms, X-Vizstream-Build-Ms, X-Vizstream-Atoms, X-Vizstream-Payload-Atoms, X-Vizstream-Assembly, X-Vizstream-Cache',
    });
    res.end(req.method === 'HEAD' ? undefined : Buffer.from(p.bytes.buffer, p.bytes.byteOffset, p.bytes.byteLength));
  });
  return router;
}
