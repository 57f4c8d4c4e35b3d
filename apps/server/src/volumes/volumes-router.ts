/**
 * `/api/volumes` routes (paths: volume-paths.ts; API reference: apps/server/README.md "Volumes").
 *
 *   meta.json, importance.json   application/json, ETag, Cache-Control: no-cache (revalidate)
 *   head.bin                     application/octet-stream (volume head: meta.json + the coarsest
 *                                brick in one message), ETag, Cache-Control: no-cache
 *   bricks/…/x_y_z.bin           application/octet-stream, ETag; with ?v=<version> equal to the
 *                                content version: Cache-Control: public, max-age=31536000, immutable;
 *                                without v: no-cache; with another v: 404 (the file has changed)
 *   bricks?list=L/X_Y_Z,…        a batch: the listed bricks' messages concatenated (brick-batch.ts,
 *                                list syntax and limits: brick-list.ts), streamed; ETag and
 *                                Cache-Control as a single brick (v likewise)
 *
 * If-None-Match is answered 304 before any loading when the file identity has been seen before.
 */
import { Router, type Request, type Response } from 'express';
import { encodeVolumeHead } from '@vizstream/codec';
import { BRICK_ENCODINGS, BRICK_SIZES, DEFAULT_VARIANT, variantName } from '@vizstream/volume';
import { createHash } from 'node:crypto';
import { HttpError } from '../http-error.ts';
import { writeBrickBatch } from './brick-batch.ts';
import { parseBrickList } from './brick-list.ts';
import type { BuiltVolume } from './built-volume.ts';
import type { VolumeLibrary } from './volume-library.ts';
import { parseVolumePath } from './volume-paths.ts';

export const IMMUTABLE = 'public, max-age=31536000, immutable';
const EXPOSE = 'ETag, X-Vizstream-Cache, X-Vizstream-Read-Ms, X-Vizstream-Build-Ms, X-Vizstream-Version, X-Vizstream-Bricks';

function matchesEtag(header: string | undefined, etag: string): boolean {
  if (header === undefined) return false;
  if (header.trim() === '*') return true;
  return header.split(',').some((t) => t.trim().replace(/^W\//, '') === etag);
}

function send(req: Request, res: Response, body: Uint8Array | string, type: string): void {
  const buf = typeof body === 'string' ? Buffer.from(body, 'utf8') : Buffer.from(body.buffer, body.byteOffset, body.byteLength);
  res.set({ 'Content-Type': type, 'Content-Length': String(buf.byteLength), 'Access-Control-Expose-Headers': EXPOSE });
  res.end(req.method === 'HEAD' ? undefined : buf);
}

/** Sets the ETag and answers 304 when it matches; true when the request is done. */
function notModified(req: Request, res: Response, etag: string, cacheControl: string): boolean {
  res.set('ETag', etag);
  res.set('Cache-Control', cacheControl);
  if (!matchesEtag(req.get('if-none-match'), etag)) return false;
  res.status(304).end();
  return true;
}

function timing(res: Response, b: BuiltVolume, cached: boolean): void {
  res.set({
    'X-Vizstream-Cache': cached ? 'hit' : 'miss',
    'X-Vizstream-Read-Ms': b.readMs.toFixed(2),
    'X-Vizstream-Build-Ms': b.buildMs.toFixed(2),
    'X-Vizstream-Version': b.version,
  });
}

export function volumesRouter(library: VolumeLibrary): Router {
  const router = Router();
  router.use(async (req: Request, res: Response) => {
    try {
      await serve(library, req, res);
    } catch (err) {
      // Never let an error answer inherit the cache headers of the success path.
      if (!res.headersSent) {
        res.removeHeader('ETag');
        res.set('Cache-Control', 'no-store');
      }
      throw err;
    }
  });
  return router;
}

async function serve(library: VolumeLibrary, req: Request, res: Response): Promise<void> {
  {
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.set('Allow', 'GET, HEAD');
      throw new HttpError(405, `${req.method} is not allowed on ${req.baseUrl}`);
    }
    let gone = false;
    res.on('close', () => {
      if (!res.writableFinished) gone = true;
    });
    const t = parseVolumePath(req.path);
    if (t.kind === 'list') {
      res.set('Cache-Control', 'no-cache');
      res.json(await library.list());
      return;
    }
    const h = await library.handle(t.id);
    if (t.kind === 'summary') {
      const st = h.key.split('\n');
      res.set('Cache-Control', 'no-cache');
      res.json({
        id: h.id,
        name: h.file.slice(h.file.lastIndexOf('/') + 1),
        bytes: Number(st[1]),
        defaultVariant: variantName(DEFAULT_VARIANT),
        base: `${req.baseUrl}/${encodeURIComponent(h.id)}/${variantName(DEFAULT_VARIANT)}/`,
        variants: { brickSizes: BRICK_SIZES, encodings: BRICK_ENCODINGS, snappy: true, pattern: '<brickSize>-<encoding>[-snappy]' },
      });
      return;
    }
    const known = library.knownVersion(h);
    const v = t.variant;
    // A batch's list is checked before anything is loaded (a malformed one costs nothing).
    const list = t.kind === 'batch' ? parseBrickList(req.query.list) : null;
    const listTag = list ? createHash('sha1').update(String(req.query.list)).digest('hex').slice(0, 16) : '';
    const tag = (version: string) => {
      if (t.kind === 'batch') return `"${version}-${variantName(v)}-batch-${listTag}"`;
      if (t.kind === 'meta') return `"${version}-${variantName(v)}-meta"`;
      if (t.kind === 'importance') return `"${version}-${v.brickSize}-importance"`;
      if (t.kind === 'head') return `"${version}-${variantName(v)}-head"`;
      return `"${version}-${variantName(v)}-${t.level}-${t.brick.join('_')}"`;
    };
    const versioned = t.kind === 'brick' || t.kind === 'batch';
    if (versioned && req.query.v !== undefined && typeof req.query.v !== 'string') throw new HttpError(400, 'v must be given once');
    const asked = versioned && typeof req.query.v === 'string' ? req.query.v : undefined;
    const control = (version: string) => (versioned && asked === version ? IMMUTABLE : 'no-cache');
    if (known !== undefined) {
      if (asked !== undefined && asked !== known) throw new HttpError(404, `volume "${h.id}" has changed: version ${asked} is gone (now ${known}); reload meta.json`);
      if (notModified(req, res, tag(known), control(known))) return;
    }
    const cached = known !== undefined;
    const b = await library.volume(h);
    if (asked !== undefined && asked !== b.version) throw new HttpError(404, `volume "${h.id}" has changed: version ${asked} is gone (now ${b.version}); reload meta.json`);
    library.check(b, v);
    if (known === undefined && notModified(req, res, tag(b.version), control(b.version))) return;
    timing(res, b, cached);
    if (t.kind === 'meta') return send(req, res, b.metaJson(v), 'application/json');
    if (t.kind === 'importance') return send(req, res, b.importanceJson(v.brickSize), 'application/json');
    if (t.kind === 'head') {
      const top = b.layout(v.brickSize).levels.length - 1;
      const brick = await library.brick(h, b, v, top, [0, 0, 0], () => gone);
      if (brick === 'gone') return;
      if (brick === null) throw new HttpError(500, `volume "${h.id}": no coarsest brick`);
      return send(req, res, encodeVolumeHead(b.metaJson(v), brick), 'application/octet-stream');
    }
    if (t.kind === 'batch') {
      const layout = b.layout(v.brickSize);
      for (const item of list!) {
        const lv = layout.levels[item.level];
        if (lv === undefined) throw new HttpError(404, `no level ${item.level}: variant ${variantName(v)} has levels 0..${layout.levels.length - 1}`);
        if (item.brick.some((c, a) => c >= lv.bricks[a]!)) throw new HttpError(404, `no brick ${item.brick.join('_')} at level ${item.level}: it has ${lv.bricks.join('x')} bricks`);
      }
      res.set('Access-Control-Expose-Headers', EXPOSE);
      if (req.method === 'HEAD') {
        res.set({ 'Content-Type': 'application/octet-stream', 'X-Vizstream-Bricks': String(list!.length) });
        res.status(200).end();
        return;
      }
      return writeBrickBatch(library, h, b, v, list!, res, () => gone);
    }
    const bytes = await library.brick(h, b, v, t.level, t.brick, () => gone);
    if (bytes === 'gone') return;
    if (bytes === null) {
      const layout = b.layout(v.brickSize);
      const lv = layout.levels[t.level];
      throw new HttpError(
        404,
        lv === undefined
          ? `no level ${t.level}: variant ${variantName(v)} has levels 0..${layout.levels.length - 1}`
          : `no brick ${t.brick.join('_')} at level ${t.level}: it has ${lv.bricks.join('x')} bricks`,
      );
    }
    send(req, res, bytes, 'application/octet-stream');
  }
}
