// One pendulum of the kernel, 32 bytes; the storage buffer is an array of these
// (pendulums/mod.rs documents the layout).

// The flip times of a pendulum the energy bound proves can never flip (Rust's NEVER_FLIPS).
override NEVER_FLIPS: f32;
struct Pendulum {
    // θa, θb (rad, from +x counter-clockwise, not wrapped), ωa, ωb (rad/s).
    state: vec4<f32>,
    // First flip time of link A and link B, s; negative while it has not flipped.
    flip_secs: vec2<f32>,
    // Whole turns (a multiple of 2π, rad) that make φ = (θ − θ_down) + offset start in (−π, π].
    phi_offset_rad: vec2<f32>,
};

