// The flip-time map: one cell per pendulum of the ensemble's grid (row 0 at the top), coloured
// by the first flip of either link through viridis, black where neither has flipped. The
// Pendulum struct and viridis are written in front of this file by flipmap.rs.

struct Map {
    // Cells across and down; the ensemble holds columns × rows pendulums, row by row.
    grid: vec2<u32>,
    viewport_px: vec2<f32>,
    // The flip time drawn at the top of the colour map, s.
    t_max_secs: f32,
    // 1 when the target stores sRGB (the hardware encodes), 0 when we must encode.
    target_is_srgb: f32,
    _pad: vec2<f32>,
};

@group(0) @binding(0) var<uniform> map: Map;
@group(0) @binding(1) var<storage, read> pendulums: array<Pendulum>;

@vertex
fn map_vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    // One triangle over the whole target.
    let xy = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u)) * 2.0 - 1.0;
    return vec4<f32>(xy, 0.0, 1.0);
}

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let low = c / 12.92;
    let high = pow((c + 0.055) / 1.055, vec3<f32>(2.4));
    return select(high, low, c <= vec3<f32>(0.04045));
}

@fragment
fn map_fs(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let grid = vec2<f32>(map.grid);
    let cell = min(vec2<u32>(position.xy / map.viewport_px * grid), map.grid - vec2<u32>(1u));
    let flip = pendulums[cell.y * map.grid.x + cell.x].flip_secs;
    // The earlier of the links' flips; a negative time is no flip.
    let first_secs = select(flip.x, flip.y, flip.x < 0.0 || (flip.y >= 0.0 && flip.y < flip.x));
    if first_secs < 0.0 {
        return vec4<f32>(0.0, 0.0, 0.0, 1.0);
    }
    var rgb = viridis(first_secs / map.t_max_secs);
    if map.target_is_srgb > 0.5 {
        rgb = srgb_to_linear(rgb);
    }
    return vec4<f32>(rgb, 1.0);
}
