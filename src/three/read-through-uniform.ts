/**
 * A material's uniform that reads and writes another object's uniform, looked up on each access:
 * a material binds its structure's uniforms through these, so a new structure (or a switch to
 * the structure's change from the bare base) needs no recompile.
 *
 * A class with accessors on its prototype rather than an object literal with `get value()`: a
 * literal makes two closures per uniform, and a scene's many materials (a glTF with hundreds)
 * each bind every structure uniform. `value` is enumerable and the rest is private, so
 * three.js's `UniformsUtils.clone` (which copies a uniform's enumerable properties, inherited
 * ones included) gives `{ value }` with the current value, as it does for a plain uniform.
 */
import type * as THREE from 'three';

/** Finds the uniform a material's `name` reads (`write`: the one a write goes to), or undefined without one. */
export type UniformResolver = (name: string, write: boolean) => THREE.IUniform | undefined;

export class ReadThroughUniform implements THREE.IUniform {
  readonly #resolve: UniformResolver;
  readonly #name: string;
  constructor(resolve: UniformResolver, name: string) {
    this.#resolve = resolve;
    this.#name = name;
  }
  /** The resolved uniform's value, null without one. */
  get value(): unknown { return this.#resolve(this.#name, false)?.value ?? null; }
  set value(v: unknown) { const u = this.#resolve(this.#name, true); if (u) u.value = v; }
}
Object.defineProperty(ReadThroughUniform.prototype, 'value', { enumerable: true });
