/**
 * The include mechanism of the material's GLSL, as a pure function (no bundler, no three.js, so
 * Node tests can run it on the files): a line `#include "file.glsl"` is replaced by that file,
 * recursively, each file at most once per shader (later includes of it are dropped, so a chunk
 * may include what it needs). three.js's own `#include <chunk>` lines (angle brackets) are left
 * for three.js.
 */
export function assembleShaderFrom(name: string, library: Readonly<Record<string, string>>): string {
  const seen = new Set<string>();
  const stack: string[] = [];
  const expand = (file: string): string => {
    const text = library[file];
    if (text === undefined) throw new Error(`shader include "${file}" not found (from ${stack.at(-1) ?? 'top level'})`);
    if (stack.includes(file)) throw new Error(`shader include cycle: ${[...stack, file].join(' → ')}`);
    if (seen.has(file)) return `// (${file} already included)`;
    seen.add(file);
    stack.push(file);
    const out = text.replace(/^[ \t]*#include[ \t]+"([\w.\-/]+)"[ \t]*$/gm, (_m, inc: string) => expand(inc));
    stack.pop();
    return out;
  };
  return expand(name);
}
