/**
 * Errors that carry an HTTP status, and the one error middleware that turns any error into
 * `{ "error": "..." }` JSON. Stack traces never leave the process.
 */
import type { ErrorRequestHandler } from 'express';

export class HttpError extends Error {
  readonly status: number;
  constructor(status: number, message: string) {
    super(message);
    this.name = 'HttpError';
    this.status = status;
  }
}

interface BodyParserError {
  type?: string;
  status?: number;
  limit?: number;
}

/** Maps an error to a status and a one-line message fit for a client. */
export function describeError(err: unknown, maxUploadBytes?: number): { status: number; message: string } {
  if (err instanceof HttpError) return { status: err.status, message: err.message };
  const e = (err ?? {}) as BodyParserError & { message?: unknown };
  if (e.type === 'entity.too.large') {
    const limit = e.limit ?? maxUploadBytes;
    return { status: 413, message: `request body too large (limit ${limit} bytes)` };
  }
  if (err instanceof URIError) return { status: 400, message: 'malformed percent-encoding in URL' };
  if (typeof e.status === 'number' && e.status >= 400 && e.status < 500) {
    return { status: e.status, message: oneLine(String(e.message ?? 'bad request')) };
  }
  return { status: 500, message: `internal error: ${oneLine(String(e.message ?? err))}` };
}

export function oneLine(s: string): string {
  return s.replace(/\s*[\r\n]+\s*/g, ' ').trim();
}

export function jsonErrorHandler(opts: { maxUploadBytes?: number; log?: (line: string) => void } = {}): ErrorRequestHandler {
  const log = opts.log ?? ((line: string) => console.error(line));
  return (err, req, res, _next) => {
    const { status, message } = describeError(err, opts.maxUploadBytes);
    if (status >= 500) log(`vizstream: ${req.method} ${req.originalUrl}: ${err instanceof Error ? (err.stack ?? err.message) : String(err)}`);
    if (res.headersSent) {
      res.destroy();
      return;
    }
    res.status(status).type('application/json').send(JSON.stringify({ error: message }));
  };
}
