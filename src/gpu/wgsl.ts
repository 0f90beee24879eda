/**
 * The WGSL sources, and how they are put together: WGSL has no includes, so an entry point's module is the shared
 * files followed by the entry file. `assembleWgsl` keeps a line map so that compilation messages name the original
 * file and line. This is the only place that imports shaders/*.wgsl.
 */
import bsplineSrc from '../../shaders/bspline.wgsl?raw';
import gridSrc from '../../shaders/ffd_grid.wgsl?raw';
import jacobianSrc from '../../shaders/ffd_jacobian.wgsl?raw';
import mapSrc from '../../shaders/ffd_map.wgsl?raw';
import gridCommonSrc from '../../shaders/grid_common.wgsl?raw';
import mesh3dSrc from '../../shaders/mesh3d.wgsl?raw';
import render2dSrc from '../../shaders/render2d.wgsl?raw';
import structsSrc from '../../shaders/structs.wgsl?raw';

export interface WgslPart {
  /** File name shown in messages, e.g. "ffd_grid.wgsl". */
  readonly name: string;
  readonly code: string;
}

export const WGSL_FILES = {
  structs: { name: 'structs.wgsl', code: structsSrc },
  gridCommon: { name: 'grid_common.wgsl', code: gridCommonSrc },
  bspline: { name: 'bspline.wgsl', code: bsplineSrc },
  grid: { name: 'ffd_grid.wgsl', code: gridSrc },
  jacobian: { name: 'ffd_jacobian.wgsl', code: jacobianSrc },
  map: { name: 'ffd_map.wgsl', code: mapSrc },
  render2d: { name: 'render2d.wgsl', code: render2dSrc },
  mesh3d: { name: 'mesh3d.wgsl', code: mesh3dSrc },
} as const satisfies Record<string, WgslPart>;

export type ShaderKind = 'grid' | 'jacobian' | 'map';

/** The parts of each entry point's module, in order. */
export const SHADER_PARTS: Record<ShaderKind, readonly WgslPart[]> = {
  grid: [WGSL_FILES.structs, WGSL_FILES.gridCommon, WGSL_FILES.grid],
  jacobian: [WGSL_FILES.structs, WGSL_FILES.gridCommon, WGSL_FILES.jacobian],
  map: [WGSL_FILES.structs, WGSL_FILES.bspline, WGSL_FILES.map],
};

interface AssembledWgsl {
  readonly code: string;
  /** Maps a 1-based line of `code` to its file and 1-based line there. */
  locate(line: number): { file: string; line: number };
}

/** Concatenates the parts (each ends with a newline). Allocates the source string. */
export function assembleWgsl(parts: readonly WgslPart[]): AssembledWgsl {
  const starts: { file: string; first: number; lines: number }[] = [];
  let code = '';
  let line = 1;
  for (const part of parts) {
    const text = part.code.endsWith('\n') ? part.code : part.code + '\n';
    const lines = text.split('\n').length - 1;
    starts.push({ file: part.name, first: line, lines });
    code += text;
    line += lines;
  }
  return {
    code,
    locate(l: number) {
      for (const s of starts) if (l >= s.first && l < s.first + s.lines) return { file: s.file, line: l - s.first + 1 };
      return { file: parts.length ? parts[parts.length - 1].name : '(empty)', line: l };
    },
  };
}

/**
 * One line per message, "file:line:column type: message", followed by the offending source line and a caret.
 * `lineNum` / `linePos` of GPUCompilationMessage are 1-based (0 when the message has no position).
 */
export function formatCompilationMessages(
  assembled: AssembledWgsl,
  messages: readonly Pick<GPUCompilationMessage, 'type' | 'message' | 'lineNum' | 'linePos'>[],
): string {
  const lines = assembled.code.split('\n');
  return messages
    .map((m) => {
      if (!m.lineNum) return `${m.type}: ${m.message}`;
      const at = assembled.locate(m.lineNum);
      const src = lines[m.lineNum - 1] ?? '';
      const caret = ' '.repeat(Math.max(0, m.linePos - 1)) + '^';
      return `${at.file}:${at.line}:${m.linePos} ${m.type}: ${m.message}\n    ${src}\n    ${caret}`;
    })
    .join('\n');
}
