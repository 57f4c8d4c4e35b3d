/** The server's volume list and variant URLs (apps/server README "Volumes"). */
import { ApiError, errorFromBody } from './api.ts';

export interface VolumeEntry {
  id: string;
  name: string;
  format: string;
  bytes: number;
}

export async function listVolumes(signal?: AbortSignal): Promise<VolumeEntry[]> {
  let res: Response;
  try {
    res = await fetch('/api/volumes', { signal, headers: { accept: 'application/json' } });
  } catch (e) {
    throw new ApiError(`Could not reach the server to list volumes: ${(e as Error).message}`);
  }
  if (!res.ok) throw errorFromBody(res.status, res.statusText, await res.text());
  const list = (await res.json()) as unknown;
  if (!Array.isArray(list)) throw new ApiError('GET /api/volumes did not return a list');
  return list
    .filter((e): e is VolumeEntry => !!e && typeof e === 'object' && typeof (e as VolumeEntry).id === 'string')
    .map((e) => ({ id: e.id, name: String(e.name ?? e.id), format: String(e.format ?? ''), bytes: Number(e.bytes ?? 0) }));
}

/** Absolute URL of a variant's base directory (meta.json, importance.json and bricks/ below it). */
export function variantBase(id: string, variant: string): string {
  return new URL(`/api/volumes/${encodeURIComponent(id)}/${variant}/`, location.href).href;
}
