//! The numbers and names Rust owns and the page asks for once, when the module has loaded: the
//! seed's scenario, the icon run's limit, the trajectory's columns and the layouts of the
//! arrays the page reads each frame.

use crate::snapshot::{FRAMING_FIELDS, SNAPSHOT_FIELDS};
use js_sys::{Array, Object, Reflect};
use twolinks_core::{
    Params, SEED_DURATION_SECS, SEED_INITIAL_STATE, STATE_NAMES, TRAJECTORY_COLUMNS,
};
use twolinks_js::params_to_js;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const CONSTANTS_OBJECT_TS: &str = r#"
/** What `constants()` returns: values in SI units, names as the seed spells them. */
export interface ConstantsObject {
  /** The seed notebook's constants. */
  seedParams: ParamsObject;
  /** The seed's initial state, keyed theta_a, theta_b (rad), omega_a, omega_b (rad/s). */
  seedState: Record<"theta_a" | "theta_b" | "omega_a" | "omega_b", number>;
  /** The seed's run, s. */
  seedRunSecs: number;
  /** The longest icon run the renderer composes, s. */
  iconRunMaxSecs: number;
  /** The trajectory's columns, as the CLI prints them. */
  trajectoryColumns: string[];
  /** The names of `Pendulum.snapshot()`'s numbers, in order. */
  snapshotFields: string[];
  /** The names of `Renderer.framing()`'s numbers, in order. */
  framingFields: string[];
  /** The chaos map: sizes (cells a side), its step, and its legend: the flip-time colour bar's
   * ends (s, on a log scale), its tick times (s), `colourBarSamples` sRGB8 colours from its
   * bottom to its top (flat r, g, b…), the "not yet" and "never" colours, and the angle
   * colouring's key (`angleKeySize`² sRGB8 colours, φa across from −π, φb up from −π, row by row
   * from the bottom). `figure`: a saved picture's background, ink and frame (sRGB8) and its
   * text size, a share of the map's side with a floor (px), as `twolinks map` draws them. */
  map: {
    sizeMin: number; sizeMax: number; sizeGpuDefault: number; sizeCpuDefault: number;
    dtSecs: number; tMaxSecs: number; tMinSecs: number; ticksSecs: number[];
    colourBar: number[]; colourBarSamples: number; notYetSrgb: number[]; neverSrgb: number[];
    angleKey: number[]; angleKeySize: number;
    figure: { backgroundSrgb: number[]; inkSrgb: number[]; frameSrgb: number[]; textShareOfSide: number; minTextPx: number };
    /** The legend's words, as `twolinks map` writes them: the swatches' and the axes' titles. */
    legend: { notYet: string; never: string; thetaATitle: string; thetaBTitle: string };
  };
  /** The butterfly: copies (the CPU's and the GPU's limits, the default), their spread ε (rad), their step (s). */
  butterfly: {
    copiesMaxCpu: number; copiesMaxGpu: number; copiesDefault: number; epsilonMaxRad: number; epsilonDefaultRad: number;
    dtSecs: number;
  };
}

/** A mark on a colour bar: its place (0 the bar's bottom, 1 its top) and its label. */
export interface BarMarkObject { fraction: number; label: string }
/** What `mapLegendScale` returns: the colour bar's heading, its ticks on the right, its marks in
 * τ on the left, the regular end of a λ_T bar and its top per τ, as `twolinks map` draws them. */
export interface MapLegendScaleObject {
  title: string; right: BarMarkObject[]; left: BarMarkObject[];
  regular: BarMarkObject | null; topPerTau: string | null;
}
"#;

fn set(object: &Object, key: &str, value: &JsValue) {
    // Setting a data property on a fresh plain object cannot fail.
    let _ = Reflect::set(object, &JsValue::from_str(key), value);
}

fn names(list: &[&str]) -> JsValue {
    list.iter()
        .map(|name| JsValue::from_str(name))
        .collect::<Array>()
        .into()
}

#[allow(clippy::cast_precision_loss)] // sizes of a few thousand
fn map_constants() -> JsValue {
    use twolinks_core::ensemble::{
        MAP_DT_SECS, MAP_SIZE_CPU_DEFAULT, MAP_SIZE_GPU_DEFAULT, MAP_SIZE_MAX, MAP_SIZE_MIN,
        MAP_T_MAX_SECS,
    };
    let map = Object::new();
    for (key, value) in [
        ("sizeMin", MAP_SIZE_MIN as f64),
        ("sizeMax", MAP_SIZE_MAX as f64),
        ("sizeGpuDefault", MAP_SIZE_GPU_DEFAULT as f64),
        ("sizeCpuDefault", MAP_SIZE_CPU_DEFAULT as f64),
        ("dtSecs", MAP_DT_SECS),
        ("tMaxSecs", MAP_T_MAX_SECS),
        (
            "tMinSecs",
            twolinks_colour::flip_time_min_secs(MAP_T_MAX_SECS),
        ),
        ("colourBarSamples", COLOUR_BAR_SAMPLES as f64),
        ("angleKeySize", ANGLE_KEY_SIZE as f64),
    ] {
        set(&map, key, &JsValue::from_f64(value));
    }
    let numbers = |values: &[f64]| -> JsValue {
        values
            .iter()
            .map(|&v| JsValue::from_f64(v))
            .collect::<Array>()
            .into()
    };
    let srgb = |colours: &mut dyn Iterator<Item = [u8; 3]>| -> JsValue {
        let flat: Vec<f64> = colours.flatten().map(f64::from).collect();
        numbers(&flat)
    };
    set(
        &map,
        "ticksSecs",
        &numbers(&twolinks_colour::flip_time_ticks_secs(MAP_T_MAX_SECS)),
    );
    let last = (COLOUR_BAR_SAMPLES - 1) as f32;
    set(
        &map,
        "colourBar",
        &srgb(
            &mut (0..COLOUR_BAR_SAMPLES)
                .map(|k| twolinks_colour::to_srgb8(twolinks_colour::viridis(k as f32 / last))),
        ),
    );
    set(
        &map,
        "notYetSrgb",
        &srgb(&mut std::iter::once(twolinks_colour::to_srgb8(
            twolinks_colour::NOT_YET_SRGB,
        ))),
    );
    set(
        &map,
        "neverSrgb",
        &srgb(&mut std::iter::once(twolinks_colour::to_srgb8(
            twolinks_colour::NEVER_SRGB,
        ))),
    );
    let key_angle = |k: usize| -> f32 {
        let cells = ANGLE_KEY_SIZE as f32;
        std::f32::consts::PI * (2.0 * (k as f32 + 0.5) / cells - 1.0)
    };
    set(
        &map,
        "angleKey",
        &srgb(&mut (0..ANGLE_KEY_SIZE * ANGLE_KEY_SIZE).map(|k| {
            let (i, j) = (k % ANGLE_KEY_SIZE, k / ANGLE_KEY_SIZE);
            twolinks_colour::to_srgb8(twolinks_colour::angle_colour(key_angle(i), key_angle(j)))
        })),
    );
    let figure = Object::new();
    for (key, colour) in [
        ("backgroundSrgb", twolinks_colour::FIGURE_BACKGROUND_SRGB),
        ("inkSrgb", twolinks_colour::FIGURE_INK_SRGB),
        ("frameSrgb", twolinks_colour::FIGURE_FRAME_SRGB),
    ] {
        set(&figure, key, &srgb(&mut std::iter::once(colour)));
    }
    set(
        &figure,
        "textShareOfSide",
        &JsValue::from_f64(twolinks_colour::FIGURE_TEXT_SHARE_OF_SIDE),
    );
    set(
        &figure,
        "minTextPx",
        &JsValue::from_f64(twolinks_colour::FIGURE_MIN_TEXT_PX),
    );
    set(&map, "figure", &figure);
    let legend = Object::new();
    for (key, words) in [
        ("notYet", twolinks_colour::legend::NOT_YET_LABEL),
        ("never", twolinks_colour::legend::NEVER_LABEL),
        ("thetaATitle", twolinks_colour::legend::THETA_A_AXIS_TITLE),
        ("thetaBTitle", twolinks_colour::legend::THETA_B_AXIS_TITLE),
    ] {
        set(&legend, key, &JsValue::from_str(words));
    }
    set(&map, "legend", &legend);
    map.into()
}

fn mark(m: &twolinks_colour::legend::BarMark) -> JsValue {
    let object = Object::new();
    set(&object, "fraction", &JsValue::from_f64(m.fraction));
    set(&object, "label", &JsValue::from_str(&m.label));
    object.into()
}

fn marks(list: &[twolinks_colour::legend::BarMark]) -> JsValue {
    list.iter().map(mark).collect::<Array>().into()
}

/// The map legend's colour bar, from the scale `twolinks map` draws (twolinks-colour's legend):
/// `quantity` "flip" (`top` the bar's top time, s) or "lyapunov" (`top` its top λ_T, s⁻¹, and
/// `t_secs` the time integrated so far); `tau_secs` the swing time τ, NaN without gravity.
#[wasm_bindgen(js_name = mapLegendScale, unchecked_return_type = "MapLegendScaleObject")]
pub fn map_legend_scale(
    quantity: &str,
    top: f64,
    t_secs: f64,
    tau_secs: f64,
) -> Result<JsValue, JsError> {
    let tau = tau_secs.is_finite().then_some(tau_secs);
    if !(top.is_finite() && top > 0.0) {
        return Err(JsError::new(&format!(
            "the colour bar's top must be a positive number, not {top}"
        )));
    }
    let scale = match quantity {
        "flip" => twolinks_colour::legend::flip_bar(top, tau),
        "lyapunov" => twolinks_colour::legend::lyapunov_bar(top, t_secs, tau),
        other => {
            return Err(JsError::new(&format!(
                "the legend's quantity is \"flip\" or \"lyapunov\", not {other:?}"
            )));
        }
    };
    let object = Object::new();
    set(&object, "title", &JsValue::from_str(scale.title));
    set(&object, "right", &marks(&scale.right));
    set(&object, "left", &marks(&scale.left));
    set(
        &object,
        "regular",
        &scale.regular.as_ref().map_or(JsValue::NULL, mark),
    );
    set(
        &object,
        "topPerTau",
        &scale
            .top_per_tau
            .as_deref()
            .map_or(JsValue::NULL, JsValue::from_str),
    );
    Ok(object.into())
}

/// Colours the page's flip-time colour bar is drawn from (a gradient between them).
const COLOUR_BAR_SAMPLES: usize = 64;
/// Cells a side of the angle colouring's key.
const ANGLE_KEY_SIZE: usize = 24;

#[allow(clippy::cast_precision_loss)] // counts up to 10⁵
fn butterfly_constants() -> JsValue {
    use twolinks_core::ensemble::{
        BUTTERFLY_DEFAULT_COPIES, BUTTERFLY_DEFAULT_EPSILON_RAD, BUTTERFLY_DT_SECS,
        BUTTERFLY_MAX_COPIES_CPU, BUTTERFLY_MAX_COPIES_GPU, BUTTERFLY_MAX_EPSILON_RAD,
    };
    let butterfly = Object::new();
    for (key, value) in [
        ("copiesMaxCpu", BUTTERFLY_MAX_COPIES_CPU as f64),
        ("copiesMaxGpu", BUTTERFLY_MAX_COPIES_GPU as f64),
        ("copiesDefault", BUTTERFLY_DEFAULT_COPIES as f64),
        ("epsilonMaxRad", BUTTERFLY_MAX_EPSILON_RAD),
        ("epsilonDefaultRad", BUTTERFLY_DEFAULT_EPSILON_RAD),
        ("dtSecs", BUTTERFLY_DT_SECS),
    ] {
        set(&butterfly, key, &JsValue::from_f64(value));
    }
    butterfly.into()
}

/// The constants the page reads from Rust rather than restating them.
#[wasm_bindgen(unchecked_return_type = "ConstantsObject")]
pub fn constants() -> JsValue {
    let object = Object::new();
    set(&object, "seedParams", &params_to_js(&Params::SEED));
    let seed_state = Object::new();
    for (name, value) in STATE_NAMES.iter().zip(SEED_INITIAL_STATE) {
        set(&seed_state, name, &JsValue::from_f64(value));
    }
    set(&object, "seedState", &seed_state);
    set(
        &object,
        "seedRunSecs",
        &JsValue::from_f64(SEED_DURATION_SECS),
    );
    #[cfg(target_arch = "wasm32")]
    set(
        &object,
        "iconRunMaxSecs",
        &JsValue::from_f64(twolinks_render::icon::ICON_MAX_DURATION_SECS),
    );
    set(&object, "trajectoryColumns", &names(&TRAJECTORY_COLUMNS));
    set(&object, "snapshotFields", &names(&SNAPSHOT_FIELDS));
    set(&object, "framingFields", &names(&FRAMING_FIELDS));
    set(&object, "map", &map_constants());
    set(&object, "butterfly", &butterfly_constants());
    object.into()
}
