// Shared by the map shaders (map.wgsl, picture.wgsl): the triangle over the whole target,
// sRGB decoding for sRGB targets, and the second colouring of the map.

fn fullscreen_vertex(i: u32) -> vec4<f32> {
    let xy = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u)) * 2.0 - 1.0;
    return vec4<f32>(xy, 0.0, 1.0);
}

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let low = c / 12.92;
    let high = pow((c + 0.055) / 1.055, vec3<f32>(2.4));
    return select(high, low, c <= vec3<f32>(0.04045));
}

// twolinks_colour::angle_colour, the same formula: red as link A swings up, green as link B
// does, blue for link A's side.
fn angle_colour(phi_a: f32, phi_b: f32) -> vec3<f32> {
    return vec3<f32>(0.5 - 0.5 * cos(phi_a), 0.5 - 0.5 * cos(phi_b), 0.5 + 0.5 * sin(phi_a));
}

// The cell of a `cells`-sided grid under the fragment at `position_px` in a square at
// `origin_px` of side `side_px`, row 0 at the bottom; x < 0 outside the square.
fn map_cell(position_px: vec2<f32>, origin_px: vec2<f32>, side_px: f32, cells: u32) -> vec2<i32> {
    let uv = (position_px - origin_px) / side_px;
    if any(uv < vec2<f32>(0.0)) || any(uv >= vec2<f32>(1.0)) {
        return vec2<i32>(-1, -1);
    }
    let n = i32(cells);
    let column = min(i32(uv.x * f32(cells)), n - 1);
    let row = min(i32((1.0 - uv.y) * f32(cells)), n - 1);
    return vec2<i32>(column, row);
}
