/**
 * The `list` query of a brick batch (`GET /api/volumes/<id>/<variant>/bricks?list=…&v=…`):
 * comma-separated `<level>/<x>_<y>_<z>` items (the per-brick path's last two segments without
 * `.bin`), e.g. `list=2/0_0_0,1/1_0_0,1/0_1_0`. At most MAX_BATCH_BRICKS items, no item twice.
 * Whether each brick exists in the variant's layout is checked by the router (404), not here.
 */
import { HttpError } from '../http-error.ts';

export const MAX_BATCH_BRICKS = 256;

export interface ListedBrick {
  level: number;
  brick: [number, number, number];
}

const ITEM = /^(0|[1-9][0-9]{0,2})\/(0|[1-9][0-9]{0,5})_(0|[1-9][0-9]{0,5})_(0|[1-9][0-9]{0,5})$/;
/** Longest accepted list text: MAX_BATCH_BRICKS of the longest items, separators included. */
const MAX_LIST_CHARS = MAX_BATCH_BRICKS * 25;

export function parseBrickList(q: unknown): ListedBrick[] {
  if (q === undefined) throw new HttpError(400, 'a brick batch needs ?list=<level>/<x>_<y>_<z>,… (e.g. list=1/0_0_0,0/1_0_0)');
  if (typeof q !== 'string') throw new HttpError(400, 'list must be given once, as one comma-separated string');
  if (q.length > MAX_LIST_CHARS) throw new HttpError(400, `list is ${q.length} characters long: at most ${MAX_BATCH_BRICKS} bricks per batch`);
  const items = q.split(',');
  if (items.length > MAX_BATCH_BRICKS) throw new HttpError(400, `list has ${items.length} bricks: at most ${MAX_BATCH_BRICKS} per batch`);
  const seen = new Set<string>();
  return items.map((s, i) => {
    const m = ITEM.exec(s);
    if (m === null) throw new HttpError(400, `list item ${i + 1} "${s.slice(0, 40)}" is not <level>/<x>_<y>_<z>`);
    if (seen.has(s)) throw new HttpError(400, `list names brick ${s} twice`);
    seen.add(s);
    return { level: Number(m[1]), brick: [Number(m[2]), Number(m[3]), Number(m[4])] };
  });
}
