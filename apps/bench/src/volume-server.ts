/**
 * Server-side preparation for the volume suite, from Node (not through the browser): build the
 * pyramid and importance of a variant (meta.json, importance.json) and, for the transfer runs,
 * encode every brick once so the browser measures transfer and decoding, not the server's first
 * encoding. Returns the bytes of every brick message: the "compressed bytes" of the link target.
 */
export interface VariantInfo { bricks: number; bytes: number; levels: number; warmMs: number }

interface Meta { levels: { level: number; bricks: [number, number, number] }[]; brickUrl: string }

export function variantBaseUrl(server: string, id: string, variant: string): string {
  return `${server}/api/volumes/${encodeURIComponent(id)}/${variant}/`;
}

async function ok(res: Response, what: string): Promise<Response> {
  if (!res.ok) throw new Error(`${what}: HTTP ${res.status} ${(await res.text()).slice(0, 300)}`);
  return res;
}

export async function warmVariant(server: string, id: string, variant: string, allBricks: boolean, concurrency = 4): Promise<VariantInfo> {
  const t0 = performance.now();
  const base = variantBaseUrl(server, id, variant);
  const meta = (await (await ok(await fetch(`${base}meta.json`), `${id} ${variant} meta.json`)).json()) as Meta;
  await (await ok(await fetch(`${base}importance.json`), `${id} ${variant} importance.json`)).arrayBuffer();
  const urls: string[] = [];
  for (const l of meta.levels) {
    for (let z = 0; z < l.bricks[2]; z++) for (let y = 0; y < l.bricks[1]; y++) for (let x = 0; x < l.bricks[0]; x++) {
      urls.push(base + meta.brickUrl.replace('{level}', String(l.level)).replace('{x}', String(x)).replace('{y}', String(y)).replace('{z}', String(z)));
    }
  }
  let bytes = 0;
  if (allBricks) {
    let next = 0;
    await Promise.all(Array.from({ length: concurrency }, async () => {
      while (next < urls.length) {
        const u = urls[next++]!;
        const n = (await (await ok(await fetch(u), u)).arrayBuffer()).byteLength;
        bytes += n;
      }
    }));
  }
  return { bricks: urls.length, bytes: allBricks ? bytes : NaN, levels: meta.levels.length, warmMs: performance.now() - t0 };
}
