/**
 * A transfer function from a local PNG (File API, thesis §6.2.5): the image is decoded by the
 * browser and its first row resampled to 256 RGBA entries.
 */
import { transferFunctionFromRow } from '@vizstream/render/volume-core';

export async function transferFunctionFromFile(file: File): Promise<Uint8Array> {
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(file, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  } catch (e) {
    throw new Error(`${file.name}: not an image the browser can decode (${(e as Error).message})`);
  }
  try {
    const w = bitmap.width;
    const canvas = new OffscreenCanvas(w, 1);
    const ctx = canvas.getContext('2d', { willReadFrequently: true });
    if (!ctx) throw new Error('no 2D canvas to read the image');
    ctx.drawImage(bitmap, 0, 0, w, 1, 0, 0, w, 1);
    return transferFunctionFromRow(ctx.getImageData(0, 0, w, 1).data, w);
  } finally {
    bitmap.close();
  }
}
