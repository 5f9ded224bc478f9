/**
 * A material's uniform that reads and writes another object's uniform, looked up on each access:
 * a material binds its structure's uniforms through these, so a new structure (or a switch to
 * the structure's change from the bare base) needs no recompile.
 *
 * A class with accessors on its prototype rather than an object literal with `get value()`: a
 * literal makes two closures per uniform, and a scene's many materials (a glTF with hundreds)
 * each bind every structure uniform.
 */
import type * as THREE from 'three';

/** Finds the uniform a material's `name` reads (`write`: the one a write goes to), or undefined without one. */
export type UniformResolver = (name: string, write: boolean) => THREE.IUniform | undefined;

export class ReadThroughUniform implements THREE.IUniform {
  constructor(private readonly resolve: UniformResolver, readonly name: string) {}
  /** The resolved uniform's value, null without one. */
  get value(): unknown { return this.resolve(this.name, false)?.value ?? null; }
  set value(v: unknown) { const u = this.resolve(this.name, true); if (u) u.value = v; }
}
