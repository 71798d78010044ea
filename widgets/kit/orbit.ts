// The 3D figure's usual set-up in one place: a scene on a canvas of the spec's size, labelled
// as an image, orbited by pointer/keys/wheel within the engine's pitch limit and the distance
// field's range (scene3d.ts orbitControls), and sphere gizmos for directions held in two state
// fields (direction.ts directionControl: a drag goes to camera.pick_direction, arrow keys step
// the fields). No mathematics here: the engine picks the point on the sphere and says where the
// tip is drawn. Used by widgets/mesh (the light, in radians), widgets/quaternion, widgets/rodrigues
// and widgets/slerp3d.
import { directionControl, type DirectionAnswer, type DirectionControl } from "./direction";
import { createScene3D, orbitControls, type OrbitOptions, type Scene3D } from "./scene3d";
import type { NumberField, State } from "./spec";
import type { Kit } from "./widget";

type OrbitState = State & { yaw: number; pitch: number; distance: number };

export interface OrbitScene extends Scene3D {
  /** Give the orbit the engine's pitch limit (camera.orbit's max_pitch) from each answer. */
  limit(maxPitch: number): void;
}

/**
 * The figure's scene with orbit controls on its canvas, bound to the state's yaw, pitch and
 * distance; null (and the figure marked failed with the `nowebgl` string) without WebGL2.
 */
export function orbitScene<S extends OrbitState>(
  k: Kit<S>,
  o: { canvas: readonly number[]; orbit: Omit<OrbitOptions, "get" | "set" | "maxPitch" | "distance">; hint: string },
): OrbitScene | null {
  const [w, h] = o.canvas;
  const scene = createScene3D(w, h);
  if (!scene) {
    k.frame.failed(k.t("nowebgl"));
    return null;
  }
  scene.canvas.setAttribute("role", "img");
  scene.canvas.setAttribute("aria-label", `${k.t("label")}. ${o.hint}`);
  let maxPitch: number | null = null;
  orbitControls(scene.canvas, {
    get: () => k.state.value,
    set: (v) => k.state.set(v as Partial<S>, { input: true }),
    maxPitch: () => maxPitch,
    distance: (k.spec.fields.distance as NumberField).range,
    ...o.orbit,
  });
  return { ...scene, limit: (p) => { maxPitch = p; } };
}

/**
 * A sphere gizmo for the direction held in the number fields `az` and `el` (degrees when
 * `degrees`, else radians, as the engine's azimuth_deg/azimuth): a drag sends the pointer to
 * camera.pick_direction with the view's yaw and pitch; arrow keys add `keyStep`/`bigStep`.
 */
export function directionGizmo<S extends OrbitState>(
  k: Kit<S>,
  o: {
    az: keyof S & string; el: keyof S & string; degrees: boolean; label: string; hint: string;
    valueText(a: DirectionAnswer): string; keyStep: number; bigStep: number;
  },
): DirectionControl {
  const get = (s: S, f: keyof S & string) => s[f] as number;
  const pick = k.latest(
    "camera.pick_direction",
    (a) => k.state.set({ [o.az]: o.degrees ? a.azimuth_deg : a.azimuth, [o.el]: o.degrees ? a.elevation_deg : a.elevation } as Partial<S>, { input: true }),
  );
  return directionControl({
    label: o.label,
    hint: o.hint,
    valueText: o.valueText,
    keyStep: o.keyStep,
    bigStep: o.bigStep,
    onPick: (x, y) => pick({ x, y, yaw: k.state.value.yaw, pitch: k.state.value.pitch }),
    onStep: (dAz, dEl) => {
      const s = k.state.value;
      k.state.set({ [o.az]: get(s, o.az) + dAz, [o.el]: get(s, o.el) + dEl } as Partial<S>, { input: true });
    },
  });
}
