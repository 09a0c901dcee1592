//! `Params`: the seed's eleven constants and the joint damping, validated by the core when
//! made; and the errors raised to Python. The error classes are the package's own Python
//! classes (python/twolinks/_errors.py), so they carry numpydoc and a `field` attribute.

use pyo3::call::PyCallArgs;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use twolinks_core::{JointDamping, Model, ParamError, Params};

/// `twolinks.ParameterError(field, message)`: a `ValueError` naming the argument or field.
pub fn parameter_error(py: Python<'_>, field: &str, message: impl Into<String>) -> PyErr {
    package_error(py, "ParameterError", (field, message.into()))
}

/// The core's [`ParamError`], its field spelled as the Python argument that carries it.
pub fn from_param_error(py: Python<'_>, error: &ParamError) -> PyErr {
    let field = python_name(error.field);
    parameter_error(py, field, format!("{field} {}", error.rule))
}

/// `twolinks.IntegrationError(message)`: a `RuntimeError` for a solver that failed part-way.
pub fn integration_error(py: Python<'_>, message: String) -> PyErr {
    package_error(py, "IntegrationError", (message,))
}

fn package_error<'py>(py: Python<'py>, class: &str, args: impl PyCallArgs<'py>) -> PyErr {
    let made = py
        .import("twolinks._errors")
        .and_then(|module| module.getattr(class))
        .and_then(|class| class.call1(args));
    match made {
        Ok(error) => PyErr::from_value(error),
        Err(import_failed) => import_failed,
    }
}

/// The Python argument a core setting is passed as; the seed's symbols stay as they are.
fn python_name(core_field: &'static str) -> &'static str {
    match core_field {
        "dt" => "dt_secs",
        "times" => "t_eval",
        "duration" => "duration_secs",
        "renorm_interval" => "renorm_interval_secs",
        other => other,
    }
}

/// The seed notebook's constants (SI units) and the joint damping, validated when made.
///
/// Parameters
/// ----------
/// l_a, l_b : float
///     Link lengths, m (> 0). Seed: 0.2, 0.15.
/// m_a, m_b : float
///     Link masses, kg (> 0). Seed: 0.1, 0.1.
/// I_a, I_b : float
///     Inertias about each link's CG, kg·m² (≥ 0). Seed: 5e-6, 5e-6.
/// x_a : float
///     O to link A's CG along A, m. Seed: 0.1.
/// x_b : float
///     p to link B's CG along B, m. Seed: 0.075.
/// x_p : float
///     O to the second pivot p along A, m (> 0). Seed: 0.2.
/// g : (float, float)
///     Gravity ``(g_x, g_y)`` in the inertial frame, m/s² (y up). Seed: (0, -9.8).
/// damping : (float, float)
///     Viscous joint damping ``(c_a, c_b)``, N·m·s/rad (≥ 0): at O on ωa, at p on ωb − ωa.
///     Not in the seed; (0, 0) by default.
///
/// Raises
/// ------
/// twolinks.ParameterError
///     A value broke its rule (a ``ValueError``; ``.field`` is the symbol, e.g. ``"m_b"``).
#[pyclass(frozen, eq, name = "Params", module = "twolinks")]
#[derive(Clone, Copy, PartialEq)]
pub struct PyParams {
    /// The eleven constants.
    pub params: Params,
    /// `c_a`, `c_b`, N·m·s/rad.
    pub damping: JointDamping,
}

impl PyParams {
    /// The validated model, damping set.
    pub fn model(&self, py: Python<'_>) -> PyResult<Model> {
        let mut model = Model::new(self.params).map_err(|e| from_param_error(py, &e))?;
        model
            .set_damping(self.damping)
            .map_err(|e| from_param_error(py, &e))?;
        Ok(model)
    }

    fn checked(py: Python<'_>, params: Params, damping: JointDamping) -> PyResult<Self> {
        let made = Self { params, damping };
        made.model(py)?;
        Ok(made)
    }
}

const SEED: Params = Params::SEED;

#[pymethods]
impl PyParams {
    #[new]
    #[pyo3(signature = (
        *,
        l_a = SEED.l_a,
        l_b = SEED.l_b,
        m_a = SEED.m_a,
        m_b = SEED.m_b,
        I_a = SEED.i_a,
        I_b = SEED.i_b,
        x_a = SEED.x_a,
        x_b = SEED.x_b,
        x_p = SEED.x_p,
        g = (SEED.g_x, SEED.g_y),
        damping = (0.0, 0.0),
    ))]
    #[allow(clippy::too_many_arguments, non_snake_case)] // the seed's eleven symbols
    fn new(
        py: Python<'_>,
        l_a: f64,
        l_b: f64,
        m_a: f64,
        m_b: f64,
        I_a: f64,
        I_b: f64,
        x_a: f64,
        x_b: f64,
        x_p: f64,
        g: (f64, f64),
        damping: (f64, f64),
    ) -> PyResult<Self> {
        let params = Params {
            l_a,
            l_b,
            m_a,
            m_b,
            i_a: I_a,
            i_b: I_b,
            x_a,
            x_b,
            x_p,
            g_x: g.0,
            g_y: g.1,
        };
        let damping = JointDamping {
            c_a: damping.0,
            c_b: damping.1,
        };
        Self::checked(py, params, damping)
    }

    /// A copy with the fields given by keyword changed (`g=(g_x, g_y)`, `damping=(c_a, c_b)`,
    /// or any field by its name, `g_x` and `c_b` included), validated again.
    #[pyo3(signature = (**changes))]
    fn replace(&self, py: Python<'_>, changes: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut params = self.params;
        let mut damping = self.damping;
        for (key, value) in changes.into_iter().flat_map(|d| d.iter()) {
            let name: String = key.extract()?;
            match name.as_str() {
                "g" => (params.g_x, params.g_y) = value.extract()?,
                "damping" => (damping.c_a, damping.c_b) = value.extract()?,
                "c_a" => damping.c_a = value.extract()?,
                "c_b" => damping.c_b = value.extract()?,
                field => match params.field_mut(field) {
                    Some(slot) => *slot = value.extract()?,
                    None => {
                        return Err(parameter_error(
                            py,
                            field,
                            format!(
                                "{field} is not a parameter (expected one of {}, g, c_a, c_b, damping)",
                                Params::FIELD_NAMES.join(", ")
                            ),
                        ));
                    }
                },
            }
        }
        Self::checked(py, params, damping)
    }

    /// Every field by name: the seed's eleven symbols, then `c_a`, `c_b`.
    #[allow(clippy::wrong_self_convention)] // Python's name for it; pyo3 methods take &self
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (name, value) in self.params.fields() {
            dict.set_item(name, value)?;
        }
        dict.set_item("c_a", self.damping.c_a)?;
        dict.set_item("c_b", self.damping.c_b)?;
        Ok(dict)
    }

    fn __repr__(&self) -> String {
        let fields: Vec<String> = self
            .params
            .fields()
            .iter()
            .filter(|(name, _)| !name.starts_with("g_"))
            .map(|(name, value)| format!("{name}={value:?}"))
            .collect();
        format!(
            "Params({}, g=({:?}, {:?}), damping=({:?}, {:?}))",
            fields.join(", "),
            self.params.g_x,
            self.params.g_y,
            self.damping.c_a,
            self.damping.c_b
        )
    }

    /// Length of link A, m.
    #[getter]
    fn l_a(&self) -> f64 {
        self.params.l_a
    }
    /// Length of link B, m.
    #[getter]
    fn l_b(&self) -> f64 {
        self.params.l_b
    }
    /// Mass of link A, kg.
    #[getter]
    fn m_a(&self) -> f64 {
        self.params.m_a
    }
    /// Mass of link B, kg.
    #[getter]
    fn m_b(&self) -> f64 {
        self.params.m_b
    }
    /// Inertia of link A about its CG, kg·m².
    #[getter(I_a)]
    fn i_a(&self) -> f64 {
        self.params.i_a
    }
    /// Inertia of link B about its CG, kg·m².
    #[getter(I_b)]
    fn i_b(&self) -> f64 {
        self.params.i_b
    }
    /// Distance from O to link A's CG along A, m.
    #[getter]
    fn x_a(&self) -> f64 {
        self.params.x_a
    }
    /// Distance from p to link B's CG along B, m.
    #[getter]
    fn x_b(&self) -> f64 {
        self.params.x_b
    }
    /// Distance from O to the second pivot p along A, m.
    #[getter]
    fn x_p(&self) -> f64 {
        self.params.x_p
    }
    /// Gravity along the inertial x axis, m/s².
    #[getter]
    fn g_x(&self) -> f64 {
        self.params.g_x
    }
    /// Gravity along the inertial y axis, m/s² (y up: Earth is −9.8).
    #[getter]
    fn g_y(&self) -> f64 {
        self.params.g_y
    }
    /// Gravity `(g_x, g_y)`, m/s².
    #[getter]
    fn g(&self) -> (f64, f64) {
        (self.params.g_x, self.params.g_y)
    }
    /// Viscous damping at O on ωa, N·m·s/rad.
    #[getter]
    fn c_a(&self) -> f64 {
        self.damping.c_a
    }
    /// Viscous damping at p on ωb − ωa, N·m·s/rad.
    #[getter]
    fn c_b(&self) -> f64 {
        self.damping.c_b
    }
    /// `(c_a, c_b)`, N·m·s/rad.
    #[getter]
    fn damping(&self) -> (f64, f64) {
        (self.damping.c_a, self.damping.c_b)
    }
}
