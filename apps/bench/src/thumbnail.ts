/** Report thumbnails: a box-filtered copy of a screenshot, embedded as PNG. */
import { encodePng, type Image } from '../../../e2e/png.ts';
import type { SectionImage } from './suite.ts';

/** A box-filtered copy at most 320 pixels wide, as an embedded PNG (keeps the report small). */
export function thumbnail(caption: string, img: Image): SectionImage {
  const f = Math.max(1, Math.ceil(img.width / 320));
  const w = Math.floor(img.width / f), h = Math.floor(img.height / f);
  const data = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    for (let ch = 0; ch < 4; ch++) {
      let sum = 0;
      for (let dy = 0; dy < f; dy++) for (let dx = 0; dx < f; dx++) sum += img.data[((y * f + dy) * img.width + x * f + dx) * 4 + ch]!;
      data[(y * w + x) * 4 + ch] = Math.round(sum / (f * f));
    }
  }
  return { caption: `${caption} (${img.width}×${img.height}, shown at 1/${f})`, pngBase64: encodePng({ width: w, height: h, data }).toString('base64'), width: w, height: h };
}
