/**
 * Mouse, touch and keyboard on the view: left-drag rotates, right-drag or shift-drag pans, the
 * wheel zooms, double-click and `f` fit. Listeners sit on the container, not the canvas, because
 * the Viewer swaps canvases when the renderer changes.
 */

export interface NavigationTarget {
  /** Pixel deltas of a rotate drag. */
  rotate(dx: number, dy: number): void;
  /** Pixel deltas of a pan drag. */
  pan(dx: number, dy: number): void;
  /** > 1 zooms in, < 1 zooms out. */
  zoom(factor: number): void;
  fit(): void;
  /** Any camera change: the app renders and updates the URL. */
  changed(): void;
  /** Start of a user interaction (stops spinning, if the app wants). */
  interacting?(): void;
}

export function installInteraction(el: HTMLElement, t: NavigationTarget): () => void {
  let mode: 'rotate' | 'pan' | null = null;
  let lastX = 0;
  let lastY = 0;
  let pointerId = -1;
  const pinch = new Map<number, { x: number; y: number }>();
  let pinchDist = 0;

  const onDown = (e: PointerEvent) => {
    if (e.pointerType === 'touch') {
      pinch.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (pinch.size === 2) {
        const [a, b] = [...pinch.values()];
        pinchDist = Math.hypot(a!.x - b!.x, a!.y - b!.y);
        mode = 'pan';
      }
    }
    if (mode !== null && e.pointerType !== 'touch') return;
    if (pinch.size <= 1) mode = e.button === 2 || e.button === 1 || e.shiftKey ? 'pan' : 'rotate';
    pointerId = e.pointerId;
    lastX = e.clientX;
    lastY = e.clientY;
    el.setPointerCapture(e.pointerId);
    el.classList.add('dragging');
    el.focus({ preventScroll: true });
    t.interacting?.();
    e.preventDefault();
  };
  const onMove = (e: PointerEvent) => {
    if (pinch.has(e.pointerId)) pinch.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pinch.size === 2) {
      const [a, b] = [...pinch.values()];
      const d = Math.hypot(a!.x - b!.x, a!.y - b!.y);
      if (pinchDist > 0 && d > 0) t.zoom(d / pinchDist);
      pinchDist = d;
      t.changed();
      return;
    }
    if (mode === null || e.pointerId !== pointerId) return;
    const dx = e.clientX - lastX;
    const dy = e.clientY - lastY;
    lastX = e.clientX;
    lastY = e.clientY;
    if (dx === 0 && dy === 0) return;
    if (mode === 'rotate') t.rotate(dx, dy);
    else t.pan(dx, dy);
    t.changed();
  };
  const onUp = (e: PointerEvent) => {
    pinch.delete(e.pointerId);
    if (pinch.size < 2) pinchDist = 0;
    if (e.pointerId !== pointerId) return;
    mode = null;
    pointerId = -1;
    if (el.hasPointerCapture(e.pointerId)) el.releasePointerCapture(e.pointerId);
    el.classList.remove('dragging');
  };
  const onWheel = (e: WheelEvent) => {
    e.preventDefault();
    const px = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaMode === 2 ? e.deltaY * 400 : e.deltaY;
    t.interacting?.();
    t.zoom(Math.exp(-px * 0.0015));
    t.changed();
  };
  const onDbl = (e: MouseEvent) => {
    e.preventDefault();
    t.fit();
    t.changed();
  };
  const onKey = (e: KeyboardEvent) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const target = e.target as HTMLElement | null;
    if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA' || target.isContentEditable)) return;
    if (e.key === 'f' || e.key === 'F') {
      e.preventDefault();
      t.fit();
      t.changed();
    }
  };
  const onMenu = (e: Event) => e.preventDefault();

  el.addEventListener('pointerdown', onDown);
  el.addEventListener('pointermove', onMove);
  el.addEventListener('pointerup', onUp);
  el.addEventListener('pointercancel', onUp);
  el.addEventListener('wheel', onWheel, { passive: false });
  el.addEventListener('dblclick', onDbl);
  el.addEventListener('contextmenu', onMenu);
  window.addEventListener('keydown', onKey);
  return () => {
    el.removeEventListener('pointerdown', onDown);
    el.removeEventListener('pointermove', onMove);
    el.removeEventListener('pointerup', onUp);
    el.removeEventListener('pointercancel', onUp);
    el.removeEventListener('wheel', onWheel);
    el.removeEventListener('dblclick', onDbl);
    el.removeEventListener('contextmenu', onMenu);
    window.removeEventListener('keydown', onKey);
  };
}
