/**
 * Byte layouts of the uniform structs in shaders/structs.wgsl, written out by hand (WGSL alignment rules: u32/f32
 * align 4 size 4, vec3 align 16 size 12, vec4 align 16 size 16, struct size rounded up to its largest alignment).
 * tests/gpu/layout.test.ts parses the WGSL and checks these tables and the writer against it. Field names are
 * the WGSL names.
 */

type WgslFieldType = 'u32' | 'f32' | 'vec3<u32>' | 'vec3<f32>';

export interface StructLayout {
  readonly name: string;
  /** Byte size of the struct. */
  readonly size: number;
  readonly fields: Readonly<Record<string, { readonly offset: number; readonly type: WgslFieldType }>>;
}

export const GRID_PARAMS = {
  name: 'GridParams',
  size: 128,
  fields: {
    counts: { offset: 0, type: 'vec3<u32>' },
    row_start: { offset: 12, type: 'u32' },
    degree: { offset: 16, type: 'vec3<u32>' },
    row_count: { offset: 28, type: 'u32' },
    size: { offset: 32, type: 'vec3<u32>' },
    tiles_x: { offset: 44, type: 'u32' },
    span_offset: { offset: 48, type: 'vec3<u32>' },
    dispatch_x: { offset: 60, type: 'u32' },
    basis_offset: { offset: 64, type: 'vec3<u32>' },
    output_kind: { offset: 76, type: 'u32' },
    deriv_offset: { offset: 80, type: 'vec3<u32>' },
    rational: { offset: 92, type: 'u32' },
    centre: { offset: 96, type: 'vec3<f32>' },
    inv_frame_det: { offset: 108, type: 'f32' },
    dim: { offset: 112, type: 'u32' },
  },
} as const satisfies StructLayout;

export const MAP_PARAMS = {
  name: 'MapParams',
  size: 144,
  fields: {
    inv0: { offset: 0, type: 'vec3<f32>' },
    count: { offset: 12, type: 'u32' },
    inv1: { offset: 16, type: 'vec3<f32>' },
    dispatch_x: { offset: 28, type: 'u32' },
    inv2: { offset: 32, type: 'vec3<f32>' },
    rational: { offset: 44, type: 'u32' },
    origin: { offset: 48, type: 'vec3<f32>' },
    inside_tol: { offset: 60, type: 'f32' },
    centre: { offset: 64, type: 'vec3<f32>' },
    dim: { offset: 76, type: 'u32' },
    degree: { offset: 80, type: 'vec3<u32>' },
    size: { offset: 96, type: 'vec3<u32>' },
    knot_offset: { offset: 112, type: 'vec3<u32>' },
    last_span: { offset: 128, type: 'vec3<u32>' },
  },
} as const satisfies StructLayout;

/** One value per field: a number for u32/f32, three numbers for a vec3. */
export type StructValues<L extends StructLayout> = {
  [K in keyof L['fields']]: L['fields'][K]['type'] extends `vec3<${string}>` ? readonly [number, number, number] : number;
};

/**
 * Writes one struct at byteOffset of the view (little-endian, as WebGPU requires). u32 fields must be integers in
 * [0, 2^32); f32 fields are rounded to f32. Allocates nothing.
 */
export function writeStruct<L extends StructLayout>(layout: L, view: DataView, byteOffset: number, values: StructValues<L>): void {
  const vals = values as Record<string, number | readonly number[]>;
  for (const [name, field] of Object.entries(layout.fields)) {
    const v = vals[name];
    const at = byteOffset + field.offset;
    const isU32 = field.type === 'u32' || field.type === 'vec3<u32>';
    const n = field.type.startsWith('vec3') ? 3 : 1;
    for (let c = 0; c < n; c++) {
      const x = n === 1 ? (v as number) : (v as readonly number[])[c];
      if (isU32) view.setUint32(at + 4 * c, x, true);
      else view.setFloat32(at + 4 * c, x, true);
    }
  }
}
