//! Property tests over valid random pendulums and states.

use proptest::prelude::*;
use twolinks_core::integrate::{FixedMethod, MethodSettings, Tolerances, sample_trajectory};
use twolinks_core::{Dual, JointDamping, Model, Params, State};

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

fn damping() -> impl Strategy<Value = JointDamping> {
    (0.0..1e-2_f64, 0.0..1e-2_f64).prop_map(|(c_a, c_b)| JointDamping { c_a, c_b })
}

/// `f(x)` and the Jacobian-vector products `J(x)·v` from one run of `derivative` in dual numbers.
fn derivative_with_tangents<const N: usize>(
    model: &Model,
    x: &State,
    directions: &[State; N],
) -> (State, [State; N]) {
    let x_dual: State<Dual<N>> = std::array::from_fn(|i| Dual::new(x[i], directions.map(|v| v[i])));
    let f = model.derivative(&x_dual);
    (
        f.map(|component| component.value),
        std::array::from_fn(|j| f.map(|component| component.tangent[j])),
    )
}

fn max_abs(v: &State) -> f64 {
    v.iter().fold(0.0, |acc, x| acc.max(x.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// The dual numbers' `J·v` against a central difference of `derivative` along `v`.
    #[test]
    fn dual_numbers_give_the_jacobian_of_the_right_hand_side(
        params in valid_params(),
        damping in damping(),
        x in state(),
        v in state(),
    ) {
        let mut model = Model::new(params).expect("valid");
        model.set_damping(damping).expect("valid");
        let (f, [jv]) = derivative_with_tangents(&model, &x, &[v]);
        let f_f64: State = model.derivative(&x);
        prop_assert_eq!(f, f_f64, "the value part is the f64 derivative, bit for bit");
        let eps = 1e-6 / max_abs(&v).max(1e-3);
        let at = |sign: f64| -> State {
            model.derivative(&std::array::from_fn(|i| x[i] + sign * eps * v[i]))
        };
        let (plus, minus) = (at(1.0), at(-1.0));
        let difference: State = std::array::from_fn(|i| (plus[i] - minus[i]) / (2.0 * eps));
        let scale = max_abs(&jv).max(1e-12);
        for i in 0..4 {
            prop_assert!(
                (jv[i] - difference[i]).abs() <= 1e-7 * scale,
                "component {}: {} against {}", i, jv[i], difference[i]
            );
        }
    }

    /// `tr J` from the dual numbers against its closed form: `−d(ln det M)/dt` of the
    /// Hamiltonian part, and the damping's `tr(M⁻¹D)` (see `crate::lyapunov`).
    #[test]
    fn the_jacobians_trace_is_the_closed_form_divergence(
        params in valid_params(),
        damping in damping(),
        x in state(),
    ) {
        let mut model = Model::new(params).expect("valid");
        model.set_damping(damping).expect("valid");
        let identity = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
        let (_, columns) = derivative_with_tangents(&model, &x, &identity);
        let trace: f64 = (0..4).map(|i| columns[i][i]).sum();
        let [theta_a, theta_b, omega_a, omega_b] = x;
        let [[m_aa, m_ab], [_, m_bb]] = model.speed_mass_matrix(&x);
        let det = m_aa * m_bb - m_ab * m_ab;
        let k_ab = params.m_b * params.x_p * params.x_b;
        // d(det M)/dt = 2·M₃₄·k_ab·sin(θa − θb)·(ωa − ωb).
        let d_det_dt = 2.0 * m_ab * k_ab * (theta_a - theta_b).sin() * (omega_a - omega_b);
        let JointDamping { c_a, c_b } = damping;
        let damping_part = -((c_a + c_b) * m_bb + c_b * (m_aa + 2.0 * m_ab)) / det;
        let closed_form = -d_det_dt / det + damping_part;
        let scale = max_abs(&columns.map(|column| max_abs(&column)));
        prop_assert!(
            (trace - closed_form).abs() <= 1e-9 * scale.max(1.0),
            "{} against {}", trace, closed_form
        );
    }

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
