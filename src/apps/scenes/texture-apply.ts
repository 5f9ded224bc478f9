/**
 * Puts a loaded texture folder (core texture-folder.ts) into a scene's structural materials,
 * per the folder's manifest: each texture replaces the scene's texture of the same role and
 * name — micro OPD tables by structure (a component whose tables are `thin-film-opd-in/out`
 * takes the folder's thin-film pair), a global texture by name (the bubble's
 * `thickness-drainage`), the reflectance texture of the paper's kind (rows m; it then stays
 * fixed: lightPath 'paper'), the intensity texture of a material with a sinc² term. A global
 * texture whose meta.thicknessMaxNm differs from the one it replaces rescales its component
 * (d = value · thicknessMaxNm, as the bubble's scale is defined). Everything is checked before
 * anything changes; `restore()` puts the scene's own textures back.
 */
import { ParameterError, type MicroOpdTables, type TextureFolder, type TextureSlot } from '../../core/index.js';
import type { StructuralColorMaterial } from '../../three/index.js';

export interface AppliedTextures {
  /** What was replaced, e.g. 'thin-film-opd-in/out → material 0 component 0'. */
  applied: string[];
  restore(): void;
}

function structureOf(t: MicroOpdTables): string {
  return t.opdIn.name.replace(/-opd-in$/, '');
}

/**
 * Applies `folder` (only the given slots, default all) to the materials. Throws ParameterError
 * (nothing changed) when a replacement does not fit a material (OPD range, rows), and when
 * nothing in the folder is used by these materials.
 */
export function applyTextureFolder(materials: readonly StructuralColorMaterial[], folder: TextureFolder, slots: readonly TextureSlot[] = ['reflectance', 'micro-opd', 'intensity', 'global']): AppliedTextures {
  const undo: (() => void)[] = [];
  const applied: string[] = [];
  const restore = () => { for (const u of undo.reverse()) u(); undo.length = 0; };
  try {
    materials.forEach((m, mi) => {
      m.components.forEach((c, i) => {
        const tables = slots.includes('micro-opd') ? folder.microTables[structureOf(c.tables)] : undefined;
        let map = m.globalMap;
        const newMap = slots.includes('global') && map && c.useGlobalMap ? folder.global[map.name] : undefined;
        if (!tables && !newMap) return;
        const oldTables = c.tables, oldScale = c.scaleNm, oldMap = m.globalMap;
        let scale = c.scaleNm;
        if (newMap && map) {
          const a = Number(map.meta.thicknessMaxNm ?? NaN), b = Number(newMap.meta.thicknessMaxNm ?? NaN);
          if (Number.isFinite(a) && Number.isFinite(b) && a > 0 && b !== a) scale = (scale * b) / a;
          map = newMap;
        }
        m.checkScale(i, scale, map, tables ?? c.tables);
        m.batch(() => {
          if (tables) m.setTables(i, tables);
          if (newMap) m.globalMap = newMap;
          m.setScale(i, scale);
        });
        undo.push(() => m.batch(() => { m.setTables(i, oldTables); m.globalMap = oldMap; m.setScale(i, oldScale); }));
        if (tables) applied.push(`${structureOf(tables)}-opd-in/out → material ${mi} component ${i}`);
        if (newMap) applied.push(`${newMap.name} → material ${mi} global texture`);
      });
      if (slots.includes('reflectance') && folder.reflectance && m.amplitudes === 'paper' && folder.reflectance.vAxis.quantity === 'waves') {
        const oldPath = m.lightPath;
        const old = m.reflectanceTexture;
        if (oldPath !== 'paper') m.lightPath = 'paper';
        try { m.setReflectanceTexture(folder.reflectance); } catch (e) { m.lightPath = oldPath; throw e; }
        undo.push(() => {
          try { m.setReflectanceTexture(null); } catch { m.setReflectanceTexture(old); } // a material built with a fixed texture has no source
          m.lightPath = oldPath;
        });
        applied.push(`${folder.reflectance.name} → material ${mi} reflectance`);
      }
      if (slots.includes('intensity') && folder.intensity && m.intensityTexture) {
        const old = m.intensityTexture;
        m.setIntensityTexture(folder.intensity);
        undo.push(() => m.setIntensityTexture(old));
        applied.push(`${folder.intensity.name} → material ${mi} intensity`);
      }
    });
  } catch (e) {
    restore();
    throw e;
  }
  if (applied.length === 0) {
    const uses = materials.flatMap((m) => [...m.components.map((c) => `${structureOf(c.tables)}-opd-in/out`), ...(m.globalMap ? [m.globalMap.name] : [])]);
    throw new ParameterError('textures', `none of the folder's textures (${folder.textures.map((t) => t.texture.name).join(', ')}) is used here; the scene uses ${[...new Set(uses)].join(', ')}${materials.some((m) => m.amplitudes === 'paper') ? ' and a reflectance R(Δ, m)' : ''}`);
  }
  return { applied, restore };
}
