/**
 * The body of a brick batch (`GET …/<variant>/bricks?list=…`): the listed bricks' messages
 * (docs/wire-format.md "Brick batch"), in the order of the list, byte for byte what
 * `bricks/<level>/<x>_<y>_<z>.bin` answers, concatenated with nothing between them. Each message
 * starts with the common 16-byte header whose u32 byteLength (offset 12) delimits it, so a client
 * decodes brick k as soon as its bytes are in. Bricks are written as they are taken from the
 * cache or encoded (chunked transfer, no Content-Length), waiting for the socket to drain, and
 * the batch stops without encoding more once the client has gone. Every listed brick is checked
 * against the layout before the first byte (router), so a batch either starts whole or is a JSON
 * error; a failure after the first byte can only cut the response short (the client sees a
 * truncated batch).
 */
import type { Response } from 'express';
import type { Variant } from '@vizstream/volume';
import type { BuiltVolume } from './built-volume.ts';
import type { ListedBrick } from './brick-list.ts';
import type { VolumeHandle, VolumeLibrary } from './volume-library.ts';

export async function writeBrickBatch(library: VolumeLibrary, h: VolumeHandle, b: BuiltVolume, v: Variant, list: readonly ListedBrick[], res: Response, gone: () => boolean): Promise<void> {
  res.set({ 'Content-Type': 'application/octet-stream', 'X-Vizstream-Bricks': String(list.length) });
  res.status(200);
  res.flushHeaders();
  for (const item of list) {
    const bytes = await library.brick(h, b, v, item.level, item.brick, gone);
    if (bytes === 'gone' || gone()) return;
    // Checked against the layout before the headers went out.
    if (bytes === null) throw new Error(`brick ${item.level}/${item.brick.join('_')} vanished from the layout`);
    const buf = Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (!res.write(buf)) await new Promise<void>((ok) => {
      const done = () => {
        res.off('drain', done);
        res.off('close', done);
        ok();
      };
      res.on('drain', done);
      res.on('close', done);
    });
  }
  res.end();
}
