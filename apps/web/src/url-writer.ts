/**
 * Address-bar updates: `history.replaceState` of the query string only when it changed, and a
 * debounced writer so a drag does not rewrite the URL on every mouse move. Pending values are
 * flushed when the page is hidden, so a link copied right after a drag holds the final state.
 * Each part of the URL (view, lighting, trajectory) has its own writer; every writer merges its
 * parameters into the current query at flush time, so they never overwrite each other.
 */

export function replaceSearch(search: string): void {
  if (search !== location.search) history.replaceState(history.state, '', `${location.pathname}${search}${location.hash}`);
}

export class DebouncedUrlWriter<T> {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: { value: T } | null = null;

  /** `toSearch` renders a value into the current query; `snapshot` copies it so later mutation of the caller's object cannot change what is written. */
  constructor(
    private readonly toSearch: (value: T) => string,
    private readonly snapshot: (value: T) => T,
    private readonly delayMs: number,
  ) {
    window.addEventListener('pagehide', () => this.flush());
    document.addEventListener('visibilitychange', () => this.flush());
  }

  /** Schedule the address bar update; repeated calls within the delay collapse into one. */
  write(value: T): void {
    this.pending = { value: this.snapshot(value) };
    if (this.timer === null) this.timer = setTimeout(() => this.flush(), this.delayMs);
  }

  /** Write the pending value now. */
  flush(): void {
    if (this.timer !== null) {
      clearTimeout(this.timer);
      this.timer = null;
    }
    if (!this.pending) return;
    const search = this.toSearch(this.pending.value);
    this.pending = null;
    replaceSearch(search);
  }
}
