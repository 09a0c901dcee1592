//! What the page's bindings (`twolinks-wasm`) and the worker's (`twolinks-physics`) share at
//! the JavaScript boundary: the panic hook that keeps a panic's message for the page, the
//! parameter object read key by key, and typed errors turned into JS `Error`s with the same
//! words the CLI prints.

mod panic;
mod params;

pub use panic::panic_message;
pub use params::{params_from_js, params_to_js};

use wasm_bindgen::JsError;

/// A Rust error as a JS `Error` with the same message.
pub fn js_error(error: impl std::fmt::Display) -> JsError {
    JsError::new(&error.to_string())
}
