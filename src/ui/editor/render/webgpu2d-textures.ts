/**
 * The textures of the 2D WebGPU renderer and their bind groups: the heat map (its canvas is redrawn every frame, so
 * it is copied every frame, at most 256 × 256) and the warped picture (copied once per image, scaled down to the
 * device's largest texture when it is bigger).
 */
import type { MeshTexture } from './textured-mesh';

const TEXTURE_USAGE = GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | GPUTextureUsage.RENDER_ATTACHMENT;

export class PaneTextures {
  private readonly sampler: GPUSampler;
  private heatTex: GPUTexture | null = null;
  private copied: { image: CanvasImageSource; texture: GPUTexture } | null = null;
  private readonly binds = new WeakMap<GPUTexture, GPUBindGroup>();

  /** `layout`: the texture bind group layout (texture at binding 2, sampler at 3). */
  constructor(
    private readonly device: GPUDevice,
    private readonly layout: GPUBindGroupLayout,
  ) {
    this.sampler = device.createSampler({ label: 'ffd-2d-linear', magFilter: 'linear', minFilter: 'linear', addressModeU: 'clamp-to-edge', addressModeV: 'clamp-to-edge' });
  }

  /** The heat map's bind group, with this frame's heat canvas copied in. */
  heat(heat: MeshTexture): GPUBindGroup {
    if (!this.heatTex || this.heatTex.width !== heat.width || this.heatTex.height !== heat.height) {
      this.heatTex?.destroy();
      this.heatTex = this.device.createTexture({ label: 'ffd-2d-heat', size: [heat.width, heat.height], format: 'rgba8unorm', usage: TEXTURE_USAGE });
    }
    this.device.queue.copyExternalImageToTexture({ source: heat.image as GPUCopyExternalImageSource }, { texture: this.heatTex }, [heat.width, heat.height]);
    return this.bindGroup(this.heatTex);
  }

  /** The picture's bind group; the image is copied when it is not the one copied last. */
  picture(pic: MeshTexture): GPUBindGroup {
    return this.bindGroup(this.pictureTexture(pic));
  }

  destroy(): void {
    this.heatTex?.destroy();
    this.copied?.texture.destroy();
  }

  private pictureTexture(pic: MeshTexture): GPUTexture {
    if (this.copied?.image === pic.image) return this.copied.texture;
    this.copied?.texture.destroy();
    const max = this.device.limits.maxTextureDimension2D;
    let source = pic.image as GPUCopyExternalImageSource;
    let w = pic.width;
    let h = pic.height;
    if (w > max || h > max) {
      // Larger than the device allows: scale down (the picture is stretched onto the lattice anyway).
      const k = max / Math.max(w, h);
      const c = document.createElement('canvas');
      c.width = Math.max(1, Math.floor(w * k));
      c.height = Math.max(1, Math.floor(h * k));
      c.getContext('2d')!.drawImage(pic.image, 0, 0, c.width, c.height);
      source = c;
      w = c.width;
      h = c.height;
    }
    const texture = this.device.createTexture({ label: 'ffd-2d-picture', size: [w, h], format: 'rgba8unorm', usage: TEXTURE_USAGE });
    this.device.queue.copyExternalImageToTexture({ source }, { texture }, [w, h]);
    this.copied = { image: pic.image, texture };
    return texture;
  }

  private bindGroup(texture: GPUTexture): GPUBindGroup {
    let bg = this.binds.get(texture);
    if (!bg) {
      bg = this.device.createBindGroup({ label: 'ffd-2d-texture', layout: this.layout, entries: [{ binding: 2, resource: texture.createView() }, { binding: 3, resource: this.sampler }] });
      this.binds.set(texture, bg);
    }
    return bg;
  }
}
