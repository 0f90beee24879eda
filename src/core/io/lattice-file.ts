/**
 * Lattices in other FFD tools' files (PyGeM `.prm`, PLOT3D `.xyz` as pyGeo reads it, SU2 FFD boxes, VTK): the
 * shape every reader and writer of `src/core/io/lattice-files/` has, so that the CLI (`ffd import`, `ffd export
 * lattice`) and the page's file picker treat them alike (docs/formats.md#lattice-files).
 *
 * A reader turns file text into one or more blocks (a multi-block PLOT3D file, an SU2 mesh with several boxes);
 * each block is a whole FFD Lab lattice, with the file's deformation as its control displacements where the file
 * has one. A writer turns a lattice back into the format's text: the undeformed control points, or the deformed
 * ones (`deformed`), as the format can hold them.
 *
 * Errors are FfdErrors whose field names the file and line, e.g.
 * `box.prm line 12 ("parameter x: 5 0 0 0.1") index i must be below the lattice's 3 points along x (got 5)`.
 */
import type { Lattice } from '../lattice/lattice';

export type LatticeFileId = 'prm' | 'plot3d' | 'su2' | 'vtk' | 'vts';

/** One lattice of a file. */
export interface LatticeBlock {
  /** What the file calls it (an SU2 FFD_TAG, "block 2" of a PLOT3D file); '' when the file names none. */
  readonly name: string;
  readonly lattice: Lattice;
}

export interface LatticeWriteOptions {
  /** Write the deformed control points (base + displacements) instead of the undeformed ones. */
  readonly deformed?: boolean;
  /** A name for the block where the format has one (SU2 FFD_TAG, a VTK title). */
  readonly name?: string;
  /**
   * SU2 only: the text of a mesh (or FFD section) file to write the box into; everything outside the box's lines
   * is kept byte for byte.
   */
  readonly into?: string;
}

export interface LatticeFileFormat {
  readonly id: LatticeFileId;
  /** As shown to users ("PyGeM parameters (.prm)"). */
  readonly label: string;
  /** File name extensions with their dot, the first the one written. */
  readonly extensions: readonly string[];
  /** The lattice dimensions the format holds. */
  readonly dims: readonly (2 | 3)[];
  /** Reads every block of a file; `file` names it in error messages. Absent for write-only formats. */
  readonly read?: (text: string, file: string) => LatticeBlock[];
  readonly write: (lattice: Lattice, options?: LatticeWriteOptions) => string;
}
