/** Splitting work that exceeds one storage binding or one dispatch into chunks. */

function gcd(a: number, b: number): number {
  while (b) [a, b] = [b, a % b];
  return a;
}

export interface Chunk {
  /** First item (output row, or point) of the chunk. */
  readonly start: number;
  readonly count: number;
}

/**
 * Splits `items` into consecutive chunks such that, for every array the chunk binds (one entry of bytesPerItem
 * each), the chunk's bytes fit in maxBytes and its byte offset is a multiple of `align` (the device's
 * minStorageBufferOffsetAlignment); at most maxPerChunk items each. Throws RangeError when a single aligned step
 * of items does not fit. Allocates the list.
 */
export function planChunks(
  items: number,
  bytesPerItem: readonly number[],
  maxBytes: number,
  align: number,
  maxPerChunk = Number.POSITIVE_INFINITY,
): Chunk[] {
  if (items <= 0) return [];
  let step = 1;
  let widest = 0;
  for (const b of bytesPerItem) {
    const s = align / gcd(align, b);
    step = (step * s) / gcd(step, s);
    widest = Math.max(widest, b);
  }
  let per = Math.min(Math.floor(maxBytes / widest), maxPerChunk);
  if (per >= items) return [{ start: 0, count: items }];
  per -= per % step;
  if (per <= 0)
    throw new RangeError(
      `one chunk of ${step} items × ${widest} bytes exceeds the binding limit ${maxBytes} bytes (or the dispatch limit)`,
    );
  const chunks: Chunk[] = [];
  for (let s = 0; s < items; s += per) chunks.push({ start: s, count: Math.min(per, items - s) });
  return chunks;
}

/**
 * A 2D dispatch for `groups` workgroups within the per-dimension limit: x·y ≥ groups, the shader folds the
 * linear id wid.x + wid.y·x and skips ids ≥ groups.
 */
export function foldDispatch(groups: number, maxPerDimension: number): [number, number] {
  if (groups <= 0) return [0, 0];
  const x = Math.min(groups, maxPerDimension);
  const y = Math.ceil(groups / x);
  if (y > maxPerDimension) throw new RangeError(`${groups} workgroups exceed ${maxPerDimension}² for one dispatch`);
  return [x, y];
}
