/**
 * The viewer's texture drop targets: one zone per texture slot (reflectance, micro OPD tables,
 * intensity, global texture). Dropping a folder written by `structural-color textures` (or its
 * manifest.json with the texture files), or choosing the files by clicking the zone, loads it
 * (core texture-folder.ts, every file validated) and replaces that slot's textures in the
 * current scene (render/texture-apply.ts); errors name the file and the problem.
 */
import { loadTextureFolder, TEXTURE_SLOTS, type TextureSlot } from '../../core/index.js';
import { applyTextureFolder } from '../scenes/texture-apply.js';
import { BROWSER_DECODERS } from '../../three/index.js';
import type { StructuralColorMaterial } from '../../three/index.js';

const LABELS: Record<TextureSlot, string> = { reflectance: 'reflectance R(Δ, m)', 'micro-opd': 'micro OPD tables', intensity: 'intensity sinc²', global: 'global texture' };

/** Every file of a drop: a dropped folder is read recursively (webkitGetAsEntry). */
async function droppedFiles(dt: DataTransfer): Promise<File[]> {
  const entries = [...dt.items].map((i) => i.webkitGetAsEntry?.()).filter((e): e is FileSystemEntry => !!e);
  if (entries.length === 0) return [...dt.files];
  const out: File[] = [];
  const walk = async (e: FileSystemEntry): Promise<void> => {
    if (e.isFile) out.push(await new Promise<File>((res, rej) => (e as FileSystemFileEntry).file(res, rej)));
    else if (e.isDirectory) {
      const reader = (e as FileSystemDirectoryEntry).createReader();
      for (;;) {
        const batch = await new Promise<FileSystemEntry[]>((res, rej) => reader.readEntries(res, rej));
        if (batch.length === 0) break;
        for (const b of batch) await walk(b);
      }
    }
  };
  for (const e of entries) await walk(e);
  return out;
}

/**
 * Installs the drop zones. `materials()` gives the current scene's structural materials;
 * `report(text, error)` shows the outcome.
 */
export function installTextureDropTargets(materials: () => readonly StructuralColorMaterial[], report: (text: string, error?: boolean) => void): HTMLElement {
  const bar = document.createElement('div');
  bar.id = 'texture-drop';
  bar.style.cssText = 'position:fixed;right:8px;bottom:8px;display:flex;gap:6px;';
  for (const slot of TEXTURE_SLOTS) {
    const zone = document.createElement('div');
    zone.className = 'texture-slot';
    zone.dataset.slot = slot;
    zone.textContent = `drop ${LABELS[slot]}`;
    zone.title = `Drop a folder written by \`structural-color textures\` (or its manifest.json and texture files), or click to choose them: its ${LABELS[slot]} replace the scene's`;
    zone.style.cssText = 'padding:6px 8px;border:1px dashed #888;border-radius:4px;background:rgba(0,0,0,.55);cursor:pointer;font-size:12px;';
    const input = document.createElement('input');
    input.type = 'file';
    input.multiple = true;
    input.style.display = 'none';
    const load = async (files: File[]) => {
      try {
        const map = new Map<string, Uint8Array>();
        for (const f of files) map.set(f.name, new Uint8Array(await f.arrayBuffer()));
        const folder = await loadTextureFolder(map, BROWSER_DECODERS);
        const { applied } = applyTextureFolder(materials(), folder, [slot]);
        report(`${LABELS[slot]}: ${applied.join('; ')}`);
      } catch (e) {
        report(`${LABELS[slot]}: ${e instanceof Error ? e.message : String(e)}`, true);
      }
    };
    input.addEventListener('change', () => { void load([...(input.files ?? [])]); input.value = ''; });
    zone.addEventListener('click', () => input.click());
    zone.addEventListener('dragover', (e) => { e.preventDefault(); e.stopPropagation(); zone.style.borderColor = '#fff'; });
    zone.addEventListener('dragleave', () => { zone.style.borderColor = '#888'; });
    zone.addEventListener('drop', (e) => {
      e.preventDefault(); e.stopPropagation(); // not the window's glTF drop
      zone.style.borderColor = '#888';
      if (e.dataTransfer) void droppedFiles(e.dataTransfer).then(load);
    });
    zone.appendChild(input);
    bar.appendChild(zone);
  }
  document.body.appendChild(bar);
  return bar;
}
