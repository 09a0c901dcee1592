//! Panics reach JavaScript as a readable message: the hook keeps it (and logs it) before the
//! module traps, and the page asks for it when a call throws.

use std::cell::RefCell;
use wasm_bindgen::prelude::*;

thread_local! {
    static PANIC_MESSAGE: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Installs the hook when the module is instantiated (not exported).
#[wasm_bindgen(start)]
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let message = format!("TwoLinks stopped on an internal error: {info}");
        log_error(&message);
        PANIC_MESSAGE.with(|slot| *slot.borrow_mut() = Some(message));
    }));
}

/// The message of the panic that stopped the module, if one did; the module is unusable then.
#[wasm_bindgen(js_name = panicMessage)]
pub fn panic_message() -> Option<String> {
    PANIC_MESSAGE.with(|slot| slot.borrow().clone())
}

#[cfg(target_arch = "wasm32")]
fn log_error(message: &str) {
    web_sys::console::error_1(&JsValue::from_str(message));
}

#[cfg(not(target_arch = "wasm32"))]
fn log_error(message: &str) {
    eprintln!("{message}");
}
