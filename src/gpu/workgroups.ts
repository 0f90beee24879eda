/** Workgroup shapes of the compute passes (the shaders' `override` constants), checked against the adapter's limits. */
import type { AdapterSummary } from './device';

/** Workgroup shapes, passed to the shaders' `override` constants. */
export interface WorkgroupSizes {
  /**
   * Grid pass tile: columns (fastest axis) × rows; default 16 × 8 (128 invocations). Staging amortises along the
   * columns, so more rows add no reuse, only workgroup memory (and, on SwiftShader, compile and run time).
   */
  gridX: number;
  gridY: number;
  /** Jacobian pass tile; default 16 × 8 (three staged arrays instead of two). */
  jacobianX: number;
  jacobianY: number;
  /** Control columns staged in workgroup memory per tile row; default 24 (≥ tile columns + degree 8). */
  tileCols: number;
  /** Point-mapping workgroup size; default 64. */
  map: number;
}

export const DEFAULT_WORKGROUPS: Readonly<WorkgroupSizes> = { gridX: 16, gridY: 8, jacobianX: 16, jacobianY: 8, tileCols: 24, map: 64 };

/**
 * Throws RangeError, naming the field, its value and the limit, when a shape has too many invocations or its staged
 * tile (2 arrays for the grid pass, 3 for the Jacobian pass, of tileY × tileCols vec4) exceeds the workgroup memory.
 */
export function checkWorkgroups(wg: Readonly<WorkgroupSizes>, lim: AdapterSummary['limits']): void {
  for (const [name, x, y, arrays] of [
    ['grid', wg.gridX, wg.gridY, 2],
    ['jacobian', wg.jacobianX, wg.jacobianY, 3],
  ] as const) {
    const most = lim.maxComputeInvocationsPerWorkgroup;
    if (!Number.isInteger(x) || !Number.isInteger(y) || x < 1 || y < 1 || x * y > most)
      throw new RangeError(`workgroups.${name} ${x}×${y} must be positive integers with at most ${most} invocations`);
    const bytes = arrays * y * wg.tileCols * 16 + 8;
    if (bytes > lim.maxComputeWorkgroupStorageSize)
      throw new RangeError(
        `workgroups.${name} with tileCols ${wg.tileCols} needs ${bytes} bytes of workgroup memory ` +
          `(limit ${lim.maxComputeWorkgroupStorageSize})`,
      );
  }
  if (!Number.isInteger(wg.tileCols) || wg.tileCols < 1)
    throw new RangeError(`workgroups.tileCols must be a positive integer (got ${wg.tileCols})`);
  if (!Number.isInteger(wg.map) || wg.map < 1 || wg.map > lim.maxComputeInvocationsPerWorkgroup)
    throw new RangeError(`workgroups.map must be an integer from 1 to ${lim.maxComputeInvocationsPerWorkgroup} (got ${wg.map})`);
}
