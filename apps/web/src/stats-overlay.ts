/** The stats.js panel in the corner of the view; click it to cycle fps / ms / memory. */
import Stats from 'stats.js';

export class StatsOverlay {
  private readonly stats = new Stats();

  constructor(parent: HTMLElement) {
    this.stats.showPanel(0);
    this.stats.dom.classList.add('stats-panel');
    this.stats.dom.title = 'stats.js: click to cycle fps / ms / MB';
    this.stats.dom.setAttribute('data-testid', 'stats');
    parent.append(this.stats.dom);
  }

  begin(): void {
    this.stats.begin();
  }

  end(): void {
    this.stats.end();
  }
}
