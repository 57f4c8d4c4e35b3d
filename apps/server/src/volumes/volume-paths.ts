/**
 * Paths below `/api/volumes`. The id may contain `/` (sent literally or as %2F); the resource is
 * recognized from the end of the path, so a variant base mirrors a pack directory:
 *
 *   (empty)                                   → list
 *   <id>                                      → summary (variants, base URL)
 *   <id>/<variant>/meta.json                  → meta.json
 *   <id>/<variant>/importance.json            → importance.json
 *   <id>/<variant>/head.bin                   → meta.json + the coarsest brick (volume head message)
 *   <id>/<variant>/bricks/<level>/<x>_<y>_<z>.bin → one brick
 *   <id>/<variant>/bricks?list=…              → a batch of bricks (brick-list.ts, brick-batch.ts)
 *
 * A variant segment that is not `<32|64|128|256|512>-<thesis|u8|u16|native>[-snappy]` is a 400.
 */
import { BRICK_SIZES, parseVariant, type Variant } from '@vizstream/volume';
import { HttpError } from '../http-error.ts';

export type VolumeTarget =
  | { kind: 'list' }
  | { kind: 'summary'; id: string }
  | { kind: 'meta'; id: string; variant: Variant }
  | { kind: 'importance'; id: string; variant: Variant }
  | { kind: 'head'; id: string; variant: Variant }
  | { kind: 'batch'; id: string; variant: Variant }
  | { kind: 'brick'; id: string; variant: Variant; level: number; brick: [number, number, number] };

export const VARIANT_HELP = `<${BRICK_SIZES.join('|')}>-<thesis|u8|u16|native>[-snappy]`;

function variantOf(s: string): Variant {
  const v = parseVariant(s);
  if (v === null) throw new HttpError(400, `unknown variant "${s}" (expected ${VARIANT_HELP}, e.g. 64-thesis)`);
  return v;
}

function idOf(parts: string[]): string {
  if (parts.length === 0) throw new HttpError(400, 'empty volume id');
  try {
    return parts.map((p) => decodeURIComponent(p)).join('/');
  } catch {
    throw new HttpError(400, 'malformed percent-encoding in volume id');
  }
}

export function parseVolumePath(rawPath: string): VolumeTarget {
  const raw = rawPath.replace(/^\/+/, '').replace(/\/+$/, '');
  if (raw === '') return { kind: 'list' };
  const parts = raw.split('/');
  const n = parts.length;
  const last = parts[n - 1]!;
  if (n >= 5 && parts[n - 3] === 'bricks') {
    const level = /^(0|[1-9][0-9]{0,2})$/.test(parts[n - 2]!) ? Number(parts[n - 2]) : NaN;
    const m = /^(0|[1-9][0-9]{0,5})_(0|[1-9][0-9]{0,5})_(0|[1-9][0-9]{0,5})\.bin$/.exec(last);
    if (Number.isNaN(level) || m === null) throw new HttpError(400, `bad brick path "${parts.slice(n - 3).join('/')}" (expected bricks/<level>/<x>_<y>_<z>.bin)`);
    return { kind: 'brick', id: idOf(parts.slice(0, n - 4)), variant: variantOf(parts[n - 4]!), level, brick: [Number(m[1]), Number(m[2]), Number(m[3])] };
  }
  if (n >= 3 && last === 'bricks') return { kind: 'batch', id: idOf(parts.slice(0, n - 2)), variant: variantOf(parts[n - 2]!) };
  if (n >= 3 && (last === 'meta.json' || last === 'importance.json' || last === 'head.bin')) {
    const id = idOf(parts.slice(0, n - 2));
    const variant = variantOf(parts[n - 2]!);
    return last === 'meta.json' ? { kind: 'meta', id, variant } : last === 'head.bin' ? { kind: 'head', id, variant } : { kind: 'importance', id, variant };
  }
  return { kind: 'summary', id: idOf(parts) };
}
