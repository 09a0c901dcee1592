//! Parameter objects from JavaScript, checked key by key as strictly as the CLI's files.

use js_sys::{Object, Reflect};
use twolinks_core::Params;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const PARAMS_OBJECT_TS: &str = r#"
/** The model constants, keyed by the seed's symbols: SI units, gravity in physics axes (y up). */
export interface ParamsObject {
  l_a: number; l_b: number; m_a: number; m_b: number; I_a: number; I_b: number;
  x_a: number; x_b: number; x_p: number; g_x: number; g_y: number;
}
"#;

/// `base` with every key of the object `value` applied: keys are the seed's symbols
/// (`l_a`, `I_b`, …), values finite or not (the model's validation names the rule broken),
/// but numbers. Unknown keys and non-numbers are refused with a message naming them.
pub fn params_from_js(value: &JsValue, base: Params) -> Result<Params, JsError> {
    if !value.is_object() || js_sys::Array::is_array(value) {
        return Err(JsError::new(
            "parameters must be an object such as { l_a: 0.2, m_b: 0.1 }",
        ));
    }
    let mut params = base;
    let object: &Object = value.unchecked_ref();
    for key in Object::keys(object).iter() {
        let name = key.as_string().unwrap_or_default();
        let field_value = Reflect::get(value, &key).unwrap_or(JsValue::UNDEFINED);
        let Some(field) = params.field_mut(&name) else {
            return Err(JsError::new(&format!(
                "unknown parameter \"{name}\" (expected one of {})",
                Params::FIELD_NAMES.join(", ")
            )));
        };
        *field = field_value.as_f64().ok_or_else(|| {
            JsError::new(&format!(
                "{name} must be a number (got {})",
                field_value.js_typeof().as_string().unwrap_or_default()
            ))
        })?;
    }
    Ok(params)
}

/// The parameters as a plain object keyed by the seed's symbols.
pub fn params_to_js(params: &Params) -> JsValue {
    let object = Object::new();
    for (name, value) in params.fields() {
        // Setting a data property on a fresh plain object cannot fail.
        let _ = Reflect::set(&object, &JsValue::from_str(name), &JsValue::from_f64(value));
    }
    object.into()
}
