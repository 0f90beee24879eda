/** FFD Lab on WebGPU: the public API of src/gpu (the only importer of shaders/*.wgsl). */
export { createEvaluator, describeBackend, AutoEvaluator, type Backend, type FfdEvaluator, type CreateEvaluatorOptions } from './evaluator';
export {
  GpuEvaluator,
  createGpuEvaluator,
  DEFAULT_WORKGROUPS,
  MAP_INSIDE_TOLERANCE_F32,
  type GpuEvaluatorOptions,
  type GridOptions,
  type GridBuffer,
  type MapBuffer,
  type GpuTiming,
  type MapResult32,
  type WorkgroupSizes,
} from './gpu-evaluator';
export { CpuEvaluator } from './cpu-evaluator';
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
