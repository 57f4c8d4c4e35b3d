/**
 * The promise behind `window.vizstream.loaded`: one per requested view. When a newer request
 * supersedes an unsettled one, the old promise follows the new one, so whoever awaits it learns
 * the outcome of what is actually shown.
 */
export class ViewDeferred<T> {
  readonly promise: Promise<T>;
  private resolveFn!: (v: T) => void;
  private rejectFn!: (e: Error) => void;
  settled = false;

  constructor() {
    this.promise = new Promise<T>((res, rej) => {
      this.resolveFn = res;
      this.rejectFn = rej;
    });
    // A rejection nobody awaits is an expected outcome (shown in the banner), not an unhandled error.
    this.promise.catch(() => undefined);
  }

  resolve(v: T): void {
    if (this.settled) return;
    this.settled = true;
    this.resolveFn(v);
  }

  reject(e: Error): void {
    if (this.settled) return;
    this.settled = true;
    this.rejectFn(e);
  }

  /** Settle like `next` does. */
  follow(next: ViewDeferred<T>): void {
    if (this.settled) return;
    this.settled = true;
    next.promise.then(this.resolveFn, this.rejectFn);
  }
}
