/**
 * Start-up profile of the harness page (what `render` does before its PNG): the render context
 * (WebGL renderer and the RoomEnvironment PMREM), the scene (its textures and materials), the
 * shader compilation (renderer.compile) and the first and second frames. Meaningful only as the
 * first call in a fresh page (the context and scenes are created once per page).
 */
import { checkInteger } from '../../core/index.js';
import { getScene, renderContext, frameSync } from './harness.js';
import { placeCamera, type SceneName } from '../scenes/index.js';

export function startupProfile(options: { scene?: SceneName; size?: number } = {}): Record<string, number> {
  const size = checkInteger('size', options.size ?? 256, 16, 4096);
  let t = performance.now();
  const ctx = renderContext();
  const context_pmrem_ms = performance.now() - t;
  const r = ctx.renderer;
  const sync = frameSync(r);
  t = performance.now();
  const s = getScene(options.scene ?? 'soap-bubble');
  s.setParams(s.defaults);
  const scene_textures_ms = performance.now() - t;
  r.setSize(size, size, false);
  s.camera.aspect = 1; s.camera.updateProjectionMatrix();
  placeCamera(s.camera, s.target, s.distance, s.defaultAzimuthDeg, s.defaultElevationDeg);
  t = performance.now();
  r.compile(s.scene, s.camera);
  sync();
  const shader_compile_ms = performance.now() - t;
  t = performance.now();
  r.render(s.scene, s.camera); sync();
  const first_frame_ms = performance.now() - t;
  t = performance.now();
  r.render(s.scene, s.camera); sync();
  const second_frame_ms = performance.now() - t;
  return { context_pmrem_ms, scene_textures_ms, shader_compile_ms, first_frame_ms, second_frame_ms };
}
