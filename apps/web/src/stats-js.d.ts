// stats.js 0.17 ships no types (and @types/stats.js is not a dependency of this app).
declare module 'stats.js' {
  export default class Stats {
    constructor();
    dom: HTMLDivElement;
    REVISION: number;
    showPanel(id: number): void;
    begin(): void;
    end(): number;
    update(): void;
  }
}
