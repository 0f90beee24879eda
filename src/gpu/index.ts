/** FFD Lab on WebGPU: the public API of src/gpu (the only importer of shaders/*.wgsl). */
export { createEvaluator, describeBackend, AutoEvaluator, type Backend, type FfdEvaluator, type CreateEvaluatorOptions } from './evaluator';
export { GpuEvaluator, createGpuEvaluator, type GpuEvaluatorOptions } from './gpu-evaluator';
export { DEFAULT_WORKGROUPS, type WorkgroupSizes } from './workgroups';
export type { BufferOptions, GridOptions, GridBuffer } from './grid-pass';
export { MAP_INSIDE_TOLERANCE_F32, type MapBuffer, type MapResult32 } from './map-pass';
export type { GpuTiming } from './timing';
export { CpuEvaluator } from './cpu-evaluator';
export { GrowableBuffer } from './buffers';
export {
  acquireGpu,
  adapterLabel,
  GpuDevice,
  GpuUnavailableError,
  GpuShaderError,
  type AcquireOptions,
  type AcquireResult,
  type AdapterSummary,
  type GpuMessage,
  type GpuMessageKind,
  type GpuState,
} from './device';
export { GRID_PARAMS, MAP_PARAMS, writeStruct, type StructLayout } from './layout';
export { assembleWgsl, formatCompilationMessages, WGSL_FILES, SHADER_PARTS, type WgslPart } from './wgsl';
