/**
 * `POST /api/upload?name=FILE`: the raw body (limited to maxUploadBytes, 413 above) is parsed at
 * once — a malformed file is a 422 with the parser's `file:line: what` — then stored under its
 * content hash. Answers 201 `{ id, name, atoms }`.
 */
import express, { Router } from 'express';
import { HttpError } from '../http-error.ts';
import type { Library } from '../library.ts';
import { parseBytes } from '../structure-cache.ts';
import { checkUploadName } from '../uploads.ts';

export function uploadRouter(library: Library, maxUploadBytes: number): Router {
  const router = Router();
  router.post('/', express.raw({ type: () => true, limit: maxUploadBytes }), async (req, res) => {
    const name = checkUploadName(req.query.name);
    const body: unknown = req.body;
    if (!Buffer.isBuffer(body) || body.byteLength === 0) throw new HttpError(400, 'empty upload: send the file as the request body');
    const bytes = new Uint8Array(body.buffer, body.byteOffset, body.byteLength);
    const { structure, parseMs } = parseBytes(bytes, name, 422);
    const stored = library.uploads.storedName(bytes, name);
    const id = await library.uploads.save(stored, bytes, name);
    library.structures.put(id, structure, parseMs);
    res.status(201).json({ id, name, atoms: structure.atomCount });
  });
  router.all('/', (req) => {
    throw new HttpError(405, `${req.method} is not allowed on /api/upload (use POST)`);
  });
  return router;
}
