//! Property tests over valid random pendulums and states.

use proptest::prelude::*;
use twolinks_core::integrate::{FixedMethod, MethodSettings, Tolerances, sample_trajectory};
use twolinks_core::{Model, Params, State};

fn valid_params() -> impl Strategy<Value = Params> {
    (
        (0.02..1.0_f64, 0.02..1.0_f64, 0.01..5.0_f64, 0.01..5.0_f64),
        (
            0.0..1e-2_f64,
            1e-6..1e-2_f64,
            -0.5..1.0_f64,
            -0.5..1.0_f64,
            0.02..1.0_f64,
        ),
        (-25.0..25.0_f64, -25.0..25.0_f64),
    )
        .prop_map(
            |((l_a, l_b, m_a, m_b), (i_a, i_b, x_a, x_b, x_p), (g_x, g_y))| Params {
                l_a,
                l_b,
                m_a,
                m_b,
                i_a,
                i_b,
                x_a,
                x_b,
                x_p,
                g_x,
                g_y,
            },
        )
}

fn state() -> impl Strategy<Value = State> {
    (
        -20.0..20.0_f64,
        -20.0..20.0_f64,
        -20.0..20.0_f64,
        -20.0..20.0_f64,
    )
        .prop_map(|(a, b, c, d)| [a, b, c, d])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn valid_pendulums_never_produce_non_finite_values(params in valid_params(), x0 in state()) {
        let model = Model::new(params).expect("the strategy builds valid parameters");
        let derivative: State = model.derivative(&x0);
        prop_assert!(derivative.iter().all(|v| v.is_finite()));
        prop_assert!(model.energy(&x0).is_finite());
        for method in [FixedMethod::Rk4, FixedMethod::Gl4] {
            let mut x = x0;
            for _ in 0..200 {
                method.step(&model, &mut x, 1e-4);
            }
            prop_assert!(x.iter().all(|v| v.is_finite()), "{:?}: {:?}", method, x);
        }
    }

    #[test]
    fn energy_drift_stays_within_each_integrators_bound(params in valid_params(), x0 in state()) {
        let model = Model::new(params).expect("valid");
        let energy_0 = model.energy(&x0);
        let scale = model.kinetic_energy(&x0) + model.potential_energy(&x0).abs() + f64::MIN_POSITIVE;
        let tolerances = Tolerances { rtol: 1e-11, atol: 1e-11 };
        for (settings, bound) in [
            (MethodSettings::Dop853(tolerances), 1e-7),
            (MethodSettings::Dopri5(tolerances), 1e-7),
        ] {
            let mut worst = 0.0_f64;
            sample_trajectory(&model, &x0, 0.5, 51, settings, |_, x| {
                worst = worst.max((model.energy(x) - energy_0).abs() / scale);
            }).expect("integrates");
            prop_assert!(worst <= bound, "{:?}: {:e}", settings, worst);
        }
    }

    #[test]
    fn any_numbers_give_a_model_or_a_named_error_never_a_panic(
        values in proptest::array::uniform11(prop_oneof![any::<f64>(), -2.0..2.0_f64]),
    ) {
        let params = Params {
            l_a: values[0], l_b: values[1], m_a: values[2], m_b: values[3], i_a: values[4], i_b: values[5],
            x_a: values[6], x_b: values[7], x_p: values[8], g_x: values[9], g_y: values[10],
        };
        match Model::new(params) {
            Ok(_) => prop_assert!(params.fields().iter().all(|(_, v)| v.is_finite())),
            Err(error) => prop_assert!(Params::FIELD_NAMES.contains(&error.field)),
        }
    }
}

/// τ = √(L/|g|) is the small-swing time of link A with link B's mass at its pivot: for two
/// simple links of length l, equal masses, it is Heyl's √(l/g), and it scales as 1/√|g|.
#[test]
fn the_swing_time_is_heyls_unit_for_simple_links() {
    use twolinks_core::{Model, Params};
    let simple = Params {
        l_a: 0.5,
        l_b: 0.5,
        m_a: 1e-9,
        m_b: 1.0,
        i_a: 1e-12,
        i_b: 1e-12,
        x_a: 0.25,
        x_b: 0.5,
        x_p: 0.5,
        ..Params::SEED
    };
    let tau = Model::new(simple)
        .expect("valid")
        .swing_time_secs()
        .expect("gravity");
    assert!((tau - (0.5_f64 / 9.8).sqrt()).abs() < 1e-6, "{tau}");
    let seed = Model::new(Params::SEED).expect("seed");
    let tau_seed = seed.swing_time_secs().expect("gravity");
    let moon = Model::new(Params {
        g_y: -9.8 / 4.0,
        ..Params::SEED
    })
    .expect("valid");
    let tau_moon = moon.swing_time_secs().expect("gravity");
    assert!((tau_moon - 2.0 * tau_seed).abs() < 1e-12);
    let none = Model::new(Params {
        g_y: 0.0,
        ..Params::SEED
    })
    .expect("valid");
    assert_eq!(none.swing_time_secs(), None);
}
