/**
 * The render pipelines of the 2D WebGPU renderer (shaders/render2d.wgsl): segment quads (`line`), discs (`dot`),
 * filled triangles (`fill`, the arrow heads) and textured meshes (`tex`), with their bind group layouts. Blending is
 * premultiplied "source over", like Canvas2D; 4× MSAA.
 */

export const SAMPLES = 4;

export interface Pipelines {
  /** Group 0: the view uniform (binding 0) and one style slot at a dynamic offset (binding 1). */
  readonly view: GPUBindGroupLayout;
  /** Group 1 of the dots: the points (binding 0) and the dot indices (binding 4). */
  readonly points: GPUBindGroupLayout;
  /** Group 1 of the lines: the points (binding 0) and the segments' index pairs (binding 1). */
  readonly segs: GPUBindGroupLayout;
  /** Group 1 of the textured meshes: the texture (binding 2) and its sampler (binding 3). */
  readonly texture: GPUBindGroupLayout;
  readonly line: GPURenderPipeline;
  readonly dot: GPURenderPipeline;
  readonly fill: GPURenderPipeline;
  readonly tex: GPURenderPipeline;
}

/** Builds the layouts and the four pipelines from the compiled module, for canvases of `format`. */
export async function buildPipelines(device: GPUDevice, module: GPUShaderModule, format: GPUTextureFormat): Promise<Pipelines> {
  const VF = GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT;
  const view = device.createBindGroupLayout({
    label: 'ffd-2d-view',
    entries: [
      { binding: 0, visibility: VF, buffer: { type: 'uniform' } },
      { binding: 1, visibility: VF, buffer: { type: 'uniform', hasDynamicOffset: true, minBindingSize: 48 } },
    ],
  });
  const points = device.createBindGroupLayout({
    label: 'ffd-2d-dots',
    entries: [
      { binding: 0, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
      { binding: 4, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
    ],
  });
  const segs = device.createBindGroupLayout({
    label: 'ffd-2d-segments',
    entries: [
      { binding: 0, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
      { binding: 1, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
    ],
  });
  const texture = device.createBindGroupLayout({
    label: 'ffd-2d-texture',
    entries: [
      { binding: 2, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float' } },
      { binding: 3, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' } },
    ],
  });
  // Premultiplied alpha (the fragment shaders output rgb·a, a), "source over" like Canvas2D.
  const blend: GPUBlendState = {
    color: { srcFactor: 'one', dstFactor: 'one-minus-src-alpha', operation: 'add' },
    alpha: { srcFactor: 'one', dstFactor: 'one-minus-src-alpha', operation: 'add' },
  };
  const make = (label: string, layouts: GPUBindGroupLayout[], vs: string, fs: string, buffers: GPUVertexBufferLayout[] = []) =>
    device.createRenderPipelineAsync({
      label: `ffd-2d-${label}`,
      layout: device.createPipelineLayout({ label: `ffd-2d-${label}`, bindGroupLayouts: layouts }),
      vertex: { module, entryPoint: vs, buffers },
      fragment: { module, entryPoint: fs, targets: [{ format, blend }] },
      primitive: { topology: 'triangle-list', cullMode: 'none' },
      multisample: { count: SAMPLES },
    });
  const [line, dot, fill, tex] = await Promise.all([
    make('line', [view, segs], 'vsLine', 'fsFlat'),
    make('dot', [view, points], 'vsDot', 'fsDot'),
    make('fill', [view], 'vsFill', 'fsFlat', [{ arrayStride: 8, attributes: [{ shaderLocation: 0, offset: 0, format: 'float32x2' }] }]),
    make('texture', [view, texture], 'vsTex', 'fsTex', [
      { arrayStride: 16, attributes: [{ shaderLocation: 0, offset: 0, format: 'float32x2' }, { shaderLocation: 1, offset: 8, format: 'float32x2' }] },
    ]),
  ]);
  return { view, points, segs, texture, line, dot, fill, tex };
}
