//! The energy ledger of a stepped pendulum: the energy at its start, and the work done on it
//! since, by cause. What is left over, `E − E₀ − W`, is the integrator's own error.

/// Energy now and where it came from since the ledger's start, J.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyLedger {
    /// E₀: total energy when the ledger started.
    pub initial_j: f64,
    /// E = T + V now.
    pub total_j: f64,
    /// T now.
    pub kinetic_j: f64,
    /// V now, under the gravity now.
    pub potential_j: f64,
    /// Work of gravity changes: at each change, the jump of V at the state of that moment.
    pub work_gravity_j: f64,
    /// Work of the hand: `∫ Q·ω dt` while something was held.
    pub work_hand_j: f64,
    /// Work of the joint damping: `∫ (−c_a·ωa² − c_b·(ωb − ωa)²) dt`, ≤ 0.
    pub work_damping_j: f64,
}

impl EnergyLedger {
    /// All the work done since the start, J.
    pub fn work_j(&self) -> f64 {
        self.work_gravity_j + self.work_hand_j + self.work_damping_j
    }

    /// `E − E₀ − W`, J: the energy that no cause accounts for, i.e. the integration error.
    pub fn drift_j(&self) -> f64 {
        self.total_j - self.initial_j - self.work_j()
    }
}
