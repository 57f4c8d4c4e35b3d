/** The density grid a request would need is over the cell budget (the server answers 413). */
export class SurfaceTooLargeError extends Error {
  readonly dims: [number, number, number];
  readonly cells: number;
  readonly maxCells: number;
  /** A spacing (Å) at which the same atoms would fit the budget. */
  readonly suggestedSpacing: number;
  constructor(dims: [number, number, number], maxCells: number, spacing: number) {
    const cells = dims[0] * dims[1] * dims[2];
    const suggested = Math.ceil(spacing * Math.cbrt(cells / maxCells) * 1.05 * 100) / 100;
    super(
      `surface grid ${dims.join(' x ')} = ${cells} cells at spacing ${spacing} Å exceeds the limit of ${maxCells} cells ` +
        `(use a spacing of at least ${suggested} Å or a smaller selection)`,
    );
    this.name = 'SurfaceTooLargeError';
    this.dims = dims;
    this.cells = cells;
    this.maxCells = maxCells;
    this.suggestedSpacing = suggested;
  }
}
