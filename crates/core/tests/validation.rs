//! Every parameter rule names its field; nothing panics on any input.

use twolinks_core::{Model, ParamRule, Params, validate_state};

#[test]
fn the_seed_is_valid() {
    assert_eq!(Params::SEED.validate(), Ok(()));
    assert_eq!(Params::default(), Params::SEED);
}

#[test]
fn every_non_finite_field_is_named() {
    for (index, name) in Params::FIELD_NAMES.iter().enumerate() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut values = Params::SEED.fields().map(|(_, v)| v);
            values[index] = bad;
            let params = from_values(values);
            let error = params.validate().expect_err("non-finite must be refused");
            assert_eq!(error.field, *name);
            assert!(matches!(error.rule, ParamRule::NotFinite(_)));
            assert!(error.to_string().starts_with(name), "{error}");
        }
    }
}

fn from_values(v: [f64; 11]) -> Params {
    Params {
        l_a: v[0],
        l_b: v[1],
        m_a: v[2],
        m_b: v[3],
        i_a: v[4],
        i_b: v[5],
        x_a: v[6],
        x_b: v[7],
        x_p: v[8],
        g_x: v[9],
        g_y: v[10],
    }
}

#[test]
fn physical_rules_name_their_field() {
    let cases: [(Params, &str); 9] = [
        (
            Params {
                l_a: 0.0,
                ..Params::SEED
            },
            "l_a",
        ),
        (
            Params {
                l_b: -0.1,
                ..Params::SEED
            },
            "l_b",
        ),
        (
            Params {
                m_a: 0.0,
                ..Params::SEED
            },
            "m_a",
        ),
        (
            Params {
                m_b: -1.0,
                ..Params::SEED
            },
            "m_b",
        ),
        (
            Params {
                x_p: 0.0,
                ..Params::SEED
            },
            "x_p",
        ),
        (
            Params {
                i_a: -1e-9,
                ..Params::SEED
            },
            "I_a",
        ),
        (
            Params {
                i_b: -1e-9,
                ..Params::SEED
            },
            "I_b",
        ),
        (
            Params {
                i_b: 0.0,
                x_b: 0.0,
                ..Params::SEED
            },
            "I_b",
        ),
        (
            Params {
                i_a: 0.0,
                x_a: 0.0,
                i_b: 0.0,
                ..Params::SEED
            },
            "I_b",
        ),
    ];
    for (params, field) in cases {
        let error = Model::new(params).expect_err("must be refused");
        assert_eq!(error.field, field, "{error}");
    }
    let singular = Params {
        i_b: 0.0,
        x_b: 0.0,
        ..Params::SEED
    }
    .validate()
    .expect_err("singular");
    assert_eq!(singular.rule, ParamRule::OuterLinkSingular);
    assert!(singular.to_string().contains("singular"), "{singular}");
}

#[test]
fn physically_odd_but_valid_pendulums_are_accepted() {
    // A point-mass outer link (I_b = 0, x_b > 0), a first link with CG behind the pivot,
    // zero gravity, sideways gravity.
    for params in [
        Params {
            i_b: 0.0,
            ..Params::SEED
        },
        Params {
            x_a: -0.05,
            ..Params::SEED
        },
        Params {
            g_x: 0.0,
            g_y: 0.0,
            ..Params::SEED
        },
        Params {
            g_x: 9.8,
            g_y: 0.0,
            ..Params::SEED
        },
    ] {
        let model = Model::new(params).expect("valid");
        let derivative: [f64; 4] = model.derivative(&[0.3, 0.3, 1.0, -1.0]);
        assert!(derivative.iter().all(|v| v.is_finite()));
    }
}

#[test]
fn states_must_be_finite_and_the_bad_component_is_named() {
    assert_eq!(validate_state(&[0.0, 1.0, -2.0, 3.0]), Ok(()));
    for (index, name) in ["theta_a", "theta_b", "omega_a", "omega_b"]
        .iter()
        .enumerate()
    {
        let mut state = [0.0; 4];
        state[index] = f64::NAN;
        assert_eq!(validate_state(&state).expect_err("NaN").field, *name);
    }
}

#[test]
fn every_field_can_be_set_by_its_name_and_the_reach_covers_the_links() {
    let mut params = Params::SEED;
    for (i, name) in Params::FIELD_NAMES.iter().enumerate() {
        *params.field_mut(name).expect("known field") = i as f64 + 0.5;
    }
    for (i, (_, value)) in params.fields().iter().enumerate() {
        assert_eq!(*value, i as f64 + 0.5);
    }
    assert!(params.field_mut("mass").is_none());
    // The seed: p at the end of A (0.2 m) and B's far end 0.15 m beyond it.
    assert!((Params::SEED.reach_m() - 0.35).abs() < 1e-15);
}
