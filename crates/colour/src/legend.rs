//! The chaos map's legend in words and numbers: what the page's legend (web/src/modes/map/legend.ts,
//! through the wasm `constants()` and `mapLegendScale`) and `twolinks map`'s figure both draw, so
//! the two say the same. Each scale is a list of marks at a fraction of the colour bar (0 its
//! bottom, 1 its top) with their labels; the drawing (bar geometry, text size) is each side's.

use crate::ticks::number_label;
use crate::{
    flip_time_fraction, flip_time_min_secs, flip_time_ticks_secs, lyapunov_fraction,
    round_ticks_from_zero,
};

/// The flip-time bar's heading.
pub const FLIP_BAR_TITLE: &str = "first flip";
/// The Lyapunov bar's heading.
pub const LYAPUNOV_BAR_TITLE: &str = "λ_T (s⁻¹)";
/// The swatch of a start that has not flipped yet.
pub const NOT_YET_LABEL: &str = "not yet";
/// The swatch of a start the energy bound proves can never flip.
pub const NEVER_LABEL: &str = "never (energy bound)";
/// The θa axis's title, under the map.
pub const THETA_A_AXIS_TITLE: &str = "θa from down (°)";
/// The θb axis's title, left of the map.
pub const THETA_B_AXIS_TITLE: &str = "θb from down (°)";

/// A mark on a colour bar: where (0 bottom, 1 top) and what it says.
#[derive(Clone, Debug, PartialEq)]
pub struct BarMark {
    /// Its place on the bar, 0 (bottom) to 1 (top).
    pub fraction: f64,
    /// Its label.
    pub label: String,
}

/// A colour bar's scale: ticks in the quantity's units on the right, marks in swing times τ on
/// the left, and for λ_T the regular end marked across the bar with its key.
#[derive(Clone, Debug, PartialEq)]
pub struct BarScale {
    /// The heading over the bar.
    pub title: &'static str,
    /// Ticks on the right, in seconds or s⁻¹, from the bottom up.
    pub right: Vec<BarMark>,
    /// Marks on the left, in τ, from the bottom up (empty without gravity).
    pub left: Vec<BarMark>,
    /// The regular end `ln(T)/T` across the bar (λ_T only), labelled for its key.
    pub regular: Option<BarMark>,
    /// The top of the bar per τ, "top: 0.75/τ" (λ_T only, with gravity).
    pub top_per_tau: Option<String>,
}

fn mark(fraction: f32, label: String) -> BarMark {
    BarMark {
        fraction: f64::from(fraction),
        label,
    }
}

/// A time on a label: "0.5 s".
pub fn seconds_label(t_secs: f64) -> String {
    format!("{} s", number_label(t_secs))
}

/// A rate on a label: "2 s⁻¹".
pub fn per_second_label(per_sec: f64) -> String {
    format!("{} s⁻¹", number_label(per_sec))
}

/// The flip-time bar topped at `t_max_secs` (log scale), with τ, 10τ, 100τ, 1000τ on the left
/// where they fall on it; `tau_secs` is `None` without gravity.
pub fn flip_bar(t_max_secs: f64, tau_secs: Option<f64>) -> BarScale {
    let at = |t_secs: f64| flip_time_fraction(t_secs, t_max_secs);
    let right = flip_time_ticks_secs(t_max_secs)
        .into_iter()
        .map(|t| mark(at(t), seconds_label(t)))
        .collect();
    let t_min = flip_time_min_secs(t_max_secs);
    let left = tau_secs.map_or_else(Vec::new, |tau| {
        [
            (1.0, "τ"),
            (10.0, "10τ"),
            (100.0, "100τ"),
            (1000.0, "1000τ"),
        ]
        .into_iter()
        .filter(|&(k, _)| (t_min..=t_max_secs).contains(&(k * tau)))
        .map(|(k, label)| mark(at(k * tau), label.to_owned()))
        .collect()
    });
    BarScale {
        title: FLIP_BAR_TITLE,
        right,
        left,
        regular: None,
        top_per_tau: None,
    }
}

/// The λ_T bar, linear from 0 to `top_per_sec`, after `t_secs` of integration: s⁻¹ on the right,
/// the round values of λ·τ on the left, and the regular end `ln(T)/T` marked: a regular orbit's
/// tangent grows about linearly in t, so its λ_T is about ln(T)/T, falling with T.
pub fn lyapunov_bar(top_per_sec: f64, t_secs: f64, tau_secs: Option<f64>) -> BarScale {
    let at = |lambda: f64| lyapunov_fraction(lambda, top_per_sec);
    let right = round_ticks_from_zero(top_per_sec)
        .into_iter()
        .map(|lambda| mark(at(lambda), per_second_label(lambda)))
        .collect();
    let left = tau_secs.map_or_else(Vec::new, |tau| {
        round_ticks_from_zero(top_per_sec * tau)
            .into_iter()
            .map(|per_swing| {
                let label = if per_swing == 0.0 {
                    "0".to_owned()
                } else {
                    format!("{}/τ", number_label(per_swing))
                };
                mark(at(per_swing / tau), label)
            })
            .collect()
    });
    let regular_per_sec = t_secs.ln() / t_secs;
    let regular = (t_secs > 1.0 && regular_per_sec < top_per_sec).then(|| {
        mark(
            at(regular_per_sec),
            format!(
                "regular: λ_T ≲ ln(T)/T = {}",
                per_second_label(regular_per_sec)
            ),
        )
    });
    BarScale {
        title: LYAPUNOV_BAR_TITLE,
        right,
        left,
        regular,
        top_per_tau: tau_secs.map(|tau| format!("top: {}/τ", number_label(top_per_sec * tau))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_flip_bar_ticks_seconds_and_swing_times() {
        let scale = flip_bar(10.0, Some(0.3));
        let labels: Vec<&str> = scale.right.iter().map(|m| m.label.as_str()).collect();
        assert_eq!(
            labels,
            ["0.1 s", "0.2 s", "0.5 s", "1 s", "2 s", "5 s", "10 s"]
        );
        assert!((scale.right[0].fraction).abs() < 1e-6);
        assert!((scale.right[6].fraction - 1.0).abs() < 1e-6);
        let left: Vec<&str> = scale.left.iter().map(|m| m.label.as_str()).collect();
        assert_eq!(left, ["τ", "10τ"]);
        assert!(flip_bar(10.0, None).left.is_empty());
    }

    #[test]
    fn the_lyapunov_bar_marks_the_regular_end_and_the_top_per_swing() {
        let scale = lyapunov_bar(2.5, 10.0, Some(0.3));
        let labels: Vec<&str> = scale.right.iter().map(|m| m.label.as_str()).collect();
        assert_eq!(labels, ["0 s⁻¹", "1 s⁻¹", "2 s⁻¹"]);
        let regular = scale.regular.expect("ln(10)/10 is under the top");
        assert_eq!(regular.label, "regular: λ_T ≲ ln(T)/T = 0.23 s⁻¹");
        assert!((regular.fraction - 0.230_258_5 / 2.5).abs() < 1e-6);
        assert_eq!(scale.top_per_tau.as_deref(), Some("top: 0.75/τ"));
        assert_eq!(scale.left[0].label, "0");
        assert!(lyapunov_bar(2.5, 0.5, None).regular.is_none());
    }
}
