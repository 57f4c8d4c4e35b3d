/**
 * Client of the server's HTTP API (docs/architecture.md). Every failure becomes an ApiError that
 * carries the server's own message (`{ "error": "..." }`) and the HTTP status.
 */

export interface StructureEntry {
  id: string;
  name: string;
  format: string;
  bytes: number;
}

export class ApiError extends Error {
  constructor(message: string, readonly status: number | null = null) {
    super(message);
    this.name = 'ApiError';
  }
}

/** The server's error text from a failed response body, or a generic one with the status. */
export function errorFromBody(status: number, statusText: string, body: string): ApiError {
  let msg = '';
  try {
    const j = JSON.parse(body) as unknown;
    if (j && typeof j === 'object' && typeof (j as { error?: unknown }).error === 'string') msg = (j as { error: string }).error;
  } catch {
    msg = body.trim().slice(0, 300);
  }
  if (!msg) msg = statusText || 'request failed';
  return new ApiError(`${msg} (HTTP ${status})`, status);
}

export async function listStructures(signal?: AbortSignal): Promise<StructureEntry[]> {
  let res: Response;
  try {
    res = await fetch('/api/structures', { signal, headers: { accept: 'application/json' } });
  } catch (e) {
    throw new ApiError(`Could not reach the server to list structures: ${(e as Error).message}`);
  }
  if (!res.ok) throw errorFromBody(res.status, res.statusText, await res.text());
  const list = (await res.json()) as unknown;
  if (!Array.isArray(list)) throw new ApiError('GET /api/structures did not return a list');
  return list.filter(
    (e): e is StructureEntry => !!e && typeof e === 'object' && typeof (e as StructureEntry).id === 'string',
  ).map((e) => ({ id: e.id, name: String(e.name ?? e.id), format: String(e.format ?? ''), bytes: Number(e.bytes ?? 0) }));
}

/** The molecular surface of a selection as a mesh message (packages/codec), coloured like the spheres. */
export async function fetchSurface(id: string, select: string, color: string, signal?: AbortSignal): Promise<Uint8Array> {
  const q = new URLSearchParams({ select, color });
  let res: Response;
  try {
    res = await fetch(`/api/structures/${encodeURIComponent(id)}/surface?${q.toString()}`, { signal });
  } catch (e) {
    throw new ApiError(`Could not reach the server for the surface: ${(e as Error).message}`);
  }
  if (!res.ok) throw errorFromBody(res.status, res.statusText, await res.text());
  return new Uint8Array(await res.arrayBuffer());
}

/** URL of a molecule message. */
export function moleculeUrl(id: string, assembly: string, grid: boolean, density?: number, assign?: 'bbox' | 'sphere'): string {
  const q = new URLSearchParams({ assembly, grid: grid ? '1' : '0' });
  if (grid && density !== undefined) q.set('density', String(density));
  if (grid && assign !== undefined) q.set('assign', assign);
  return `/api/structures/${encodeURIComponent(id)}?${q.toString()}`;
}

/**
 * Upload a local file (raw body) with progress; resolves to the id the server gave it.
 * XMLHttpRequest because fetch has no upload progress events.
 */
export function uploadFile(
  file: File,
  onProgress: (loaded: number, total: number) => void,
): { promise: Promise<string>; abort: () => void } {
  const xhr = new XMLHttpRequest();
  const promise = new Promise<string>((resolve, reject) => {
    xhr.open('POST', `/api/upload?name=${encodeURIComponent(file.name)}`);
    xhr.setRequestHeader('content-type', 'application/octet-stream');
    xhr.responseType = 'text';
    xhr.upload.onprogress = (e) => onProgress(e.loaded, e.lengthComputable ? e.total : file.size);
    xhr.onload = () => {
      if (xhr.status < 200 || xhr.status >= 300) {
        reject(errorFromBody(xhr.status, xhr.statusText, xhr.responseText));
        return;
      }
      try {
        const j = JSON.parse(xhr.responseText) as { id?: unknown };
        if (typeof j.id !== 'string') throw new Error('no id');
        resolve(j.id);
      } catch {
        reject(new ApiError(`Upload of ${file.name}: the server answered without an id`, xhr.status));
      }
    };
    xhr.onerror = () => reject(new ApiError(`Upload of ${file.name} failed: network error`));
    xhr.onabort = () => reject(new ApiError(`Upload of ${file.name} cancelled`));
    xhr.send(file);
  });
  return { promise, abort: () => xhr.abort() };
}

/** One topology + trajectory pair the server can stream (`GET /api/trajectories`). */
export interface TrajectoryEntry {
  id: string;
  topology: string;
  trajectory: string;
  atoms: number;
  frames: number;
}

export async function listTrajectories(signal?: AbortSignal): Promise<TrajectoryEntry[]> {
  let res: Response;
  try {
    res = await fetch('/api/trajectories', { signal, headers: { accept: 'application/json' } });
  } catch (e) {
    throw new ApiError(`Could not reach the server to list trajectories: ${(e as Error).message}`);
  }
  if (!res.ok) throw errorFromBody(res.status, res.statusText, await res.text());
  const list = (await res.json()) as unknown;
  if (!Array.isArray(list)) throw new ApiError('GET /api/trajectories did not return a list');
  return list
    .filter((e): e is TrajectoryEntry => !!e && typeof e === 'object' && typeof (e as TrajectoryEntry).id === 'string')
    .map((e) => ({
      id: e.id,
      topology: String(e.topology ?? ''),
      trajectory: String(e.trajectory ?? e.id),
      atoms: Number(e.atoms ?? 0),
      frames: Number(e.frames ?? 0),
    }));
}

/** The trajectory WebSocket of the server that served this page. */
export function trajectorySocketUrl(): string {
  const u = new URL('/ws/trajectory', location.href);
  u.protocol = u.protocol === 'https:' ? 'wss:' : 'ws:';
  return u.href;
}
