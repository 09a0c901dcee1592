// The butterfly's copies drawn from the GPU's own states: one invocation per copy writes its
// capsules (its outer end's last step as a short trace, then link A and link B, in the layout
// of the Rust `Capsule`, 9 f32 each) straight into the instance buffer the capsule pipeline
// draws, and folds its angle distance from the twin (pendulum 0) into the spread. The Pendulum
// struct and `rainbow` are appended to this file; the override constants are Rust's (gpu.rs).

override WORKGROUP_SIZE: u32;
// std::f32::consts::TAU.
override TAU_F32: f32;

struct Draw {
    // Where the pivot is on the target and the scale, device px (y down).
    origin_px: vec2<f32>,
    px_per_m: f32,
    link_radius_px: f32,
    trace_radius_px: f32,
    alpha: f32,
    copies: u32,
    // 1 once the copies' ends of the last frame are known (their trace segments show).
    has_previous: u32,
    // The links' geometry, m (Params: l_a, l_b, x_a, x_b, x_p).
    l_a: f32,
    l_b: f32,
    x_a: f32,
    x_b: f32,
    x_p: f32,
    _pad0: f32,
    _pad1: f32,
    _pad2: f32,
};

@group(0) @binding(0) var<uniform> draw: Draw;
@group(0) @binding(1) var<storage, read> pendulums: array<Pendulum>;
@group(0) @binding(2) var<storage, read_write> capsules: array<f32>;
// Each copy's outer end at the last frame, m.
@group(0) @binding(3) var<storage, read_write> previous_ends: array<vec2<f32>>;
// The largest distance from the twin, as the bits of a non-negative f32 (they order as u32).
@group(0) @binding(4) var<storage, read_write> spread_bits: atomic<u32>;

const FLOATS_PER_CAPSULE: u32 = 9u;
const CAPSULES_PER_COPY: u32 = 3u;

fn to_px(p_m: vec2<f32>) -> vec2<f32> {
    return draw.origin_px + vec2<f32>(p_m.x, -p_m.y) * draw.px_per_m;
}

fn write_capsule(slot: u32, p0_m: vec2<f32>, p1_m: vec2<f32>, radius_px: f32, colour: vec4<f32>) {
    let base = slot * FLOATS_PER_CAPSULE;
    let p0 = to_px(p0_m);
    let p1 = to_px(p1_m);
    capsules[base] = p0.x;
    capsules[base + 1u] = p0.y;
    capsules[base + 2u] = p1.x;
    capsules[base + 3u] = p1.y;
    capsules[base + 4u] = radius_px;
    capsules[base + 5u] = colour.r;
    capsules[base + 6u] = colour.g;
    capsules[base + 7u] = colour.b;
    capsules[base + 8u] = colour.a;
}

// x wrapped into [−π, π): a whole turn apart is the same pose.
fn wrap_pi(x: f32) -> f32 {
    return x - TAU_F32 * floor(x / TAU_F32 + 0.5);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn draw_copies(
    @builtin(global_invocation_id) id: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
) {
    let copy = id.x + id.y * groups.x * WORKGROUP_SIZE;
    if copy >= draw.copies {
        return;
    }
    let twin = pendulums[0].state;
    let x = pendulums[copy + 1u].state;
    // Model::points: link A along â from the pivot, link B along b̂ from P = x_p·â.
    let a_hat = vec2<f32>(cos(x.x), sin(x.x));
    let b_hat = vec2<f32>(cos(x.y), sin(x.y));
    let pivot_p = draw.x_p * a_hat;
    let a_start = (draw.x_a - 0.5 * draw.l_a) * a_hat;
    let a_end = (draw.x_a + 0.5 * draw.l_a) * a_hat;
    let b_start = pivot_p + (draw.x_b - 0.5 * draw.l_b) * b_hat;
    let b_end = pivot_p + (draw.x_b + 0.5 * draw.l_b) * b_hat;

    let hue = f32(copy) / f32(max(draw.copies, 2u) - 1u);
    let colour = vec4<f32>(rainbow(hue), draw.alpha);
    let first = copy * CAPSULES_PER_COPY;
    // The first frame has no last end: a trace of no length and no colour.
    let previous = select(b_end, previous_ends[copy], draw.has_previous == 1u);
    let trace_alpha = select(0.0, 0.5 * draw.alpha, draw.has_previous == 1u);
    write_capsule(first, previous, b_end, draw.trace_radius_px, vec4<f32>(colour.rgb, trace_alpha));
    write_capsule(first + 1u, a_start, a_end, draw.link_radius_px, colour);
    write_capsule(first + 2u, b_start, b_end, draw.link_radius_px, colour);
    previous_ends[copy] = b_end;

    let distance = length(vec2<f32>(wrap_pi(x.x - twin.x), wrap_pi(x.y - twin.y)));
    // A copy gone non-finite does not hide the rest (as Butterfly::spread_rad).
    if distance >= 0.0 && distance < 1e30 {
        atomicMax(&spread_bits, bitcast<u32>(distance));
    }
}
