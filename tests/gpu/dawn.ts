/**
 * WebGPU in Node for the GPU tests: Dawn from the npm package `webgpu`, on SwiftShader's Vulkan driver when there
 * is no GPU (docs/architecture.md#headless-chromium-and-webgpu). Dawn needs a Vulkan loader (libvulkan.so.1). Debian's Chromium ships one
 * beside its SwiftShader driver, outside the library path, and the library path cannot change inside a running
 * process; Dawn also looks beside its own binary, so when the system has no loader the binary is staged
 * (hard-linked, or copied) into node_modules/.cache/ffd-lab-dawn next to a link to Chromium's loader.
 */
import { copyFileSync, existsSync, linkSync, mkdirSync, readFileSync, renameSync, rmSync, statSync, symlinkSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';

const ROOT = resolve(__dirname, '../..');
const CHROMIUM_DIR = '/usr/lib/chromium';
const SWIFTSHADER_ICD = join(CHROMIUM_DIR, 'vk_swiftshader_icd.json');
const SYSTEM_LOADERS = [
  '/usr/lib/x86_64-linux-gnu/libvulkan.so.1',
  '/usr/lib/aarch64-linux-gnu/libvulkan.so.1',
  '/usr/lib64/libvulkan.so.1',
  '/usr/lib/libvulkan.so.1',
  '/lib/x86_64-linux-gnu/libvulkan.so.1',
];

export interface NodeGpu {
  readonly gpu: GPU;
  /** How Dawn was loaded (for the test log). */
  readonly how: string;
}

interface DawnModule {
  create(flags: string[]): GPU;
  globals: Record<string, unknown>;
}

function hasSystemLoader(): boolean {
  const dirs = (process.env.LD_LIBRARY_PATH ?? '').split(':').filter(Boolean);
  return [...SYSTEM_LOADERS, ...dirs.map((d) => join(d, 'libvulkan.so.1'))].some((p) => existsSync(p));
}

function stagedBinary(original: string): string {
  const version = (JSON.parse(readFileSync(join(ROOT, 'node_modules/webgpu/package.json'), 'utf8')) as { version: string }).version;
  const dir = join(ROOT, 'node_modules/.cache/ffd-lab-dawn', version);
  const binary = join(dir, 'dawn.node');
  const loader = join(dir, 'libvulkan.so.1');
  mkdirSync(dir, { recursive: true });
  // Test files run in parallel processes: stage under a private name, then rename (atomic) into place.
  if (!existsSync(binary) || statSync(binary).size !== statSync(original).size) {
    const tmp = `${binary}.${process.pid}.tmp`;
    rmSync(tmp, { force: true });
    try {
      linkSync(original, tmp);
    } catch {
      copyFileSync(original, tmp);
    }
    renameSync(tmp, binary);
  }
  if (!existsSync(loader)) {
    const tmp = `${loader}.${process.pid}.tmp`;
    rmSync(tmp, { force: true });
    symlinkSync(join(CHROMIUM_DIR, 'libvulkan.so.1'), tmp);
    renameSync(tmp, loader);
  }
  return binary;
}

let cached: NodeGpu | null = null;

/** Loads Dawn once per process and installs its WebGPU globals (GPUBufferUsage, …). */
export function nodeGpu(): NodeGpu {
  if (cached) return cached;
  if (!process.env.VK_ICD_FILENAMES && existsSync(SWIFTSHADER_ICD)) process.env.VK_ICD_FILENAMES = SWIFTSHADER_ICD;
  const require = createRequire(join(ROOT, 'package.json'));
  const original = join(dirname(require.resolve('webgpu')), 'dist', `${process.platform}-${process.arch}`, 'dawn.node');
  let how = `npm webgpu (${original})`;
  let binary = original;
  if (process.platform === 'linux' && !hasSystemLoader() && existsSync(join(CHROMIUM_DIR, 'libvulkan.so.1'))) {
    binary = stagedBinary(original);
    how = `npm webgpu staged beside Chromium's Vulkan loader (${binary})`;
  }
  const dawn = require(binary) as DawnModule;
  Object.assign(globalThis, dawn.globals);
  cached = { gpu: dawn.create([]), how: `${how}, VK_ICD_FILENAMES=${process.env.VK_ICD_FILENAMES ?? '(unset)'}` };
  return cached;
}
