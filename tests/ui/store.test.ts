import { describe, expect, it } from 'vitest';
import { presetById } from '../../src/ui/state/presets';
import { Store, type Change } from '../../src/ui/state/store';

function open(): { store: Store; seen: Change[][] } {
  const { lattice, name, view } = presetById('fig-3-3')!.build();
  const store = new Store(lattice, name, view);
  const seen: Change[][] = [];
  store.subscribe((c) => seen.push([...c].sort()));
  return { store, seen };
}

describe('Store.edit', () => {
  it('is one undo step that notifies the change', () => {
    const { store, seen } = open();
    store.edit(() => (store.lattice.displacements[0] = 0.25));
    expect(seen).toEqual([['values'], ['history']]);
    expect(store.canUndo).toBe(true);
    store.undo();
    expect(store.lattice.displacements[0]).toBe(0);
    expect(store.canUndo).toBe(false);
  });

  it('that changes nothing notifies nothing and records no step', () => {
    const { store, seen } = open();
    const k = 2 * (1 * 4 + 1); // [1;1], moved by (0.3, 0.4) in fig. 3.3
    store.edit(() => (store.lattice.displacements[k] = 0.3));
    expect(seen).toEqual([]);
    expect(store.canUndo).toBe(false);
  });

  it('inside a gesture always notifies (the gesture commits once)', () => {
    const { store, seen } = open();
    store.begin();
    store.edit(() => (store.lattice.displacements[0] = 0));
    expect(seen).toEqual([['values']]);
    expect(store.commit()).toBe(false);
  });
});
