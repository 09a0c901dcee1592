// A CPU-coloured map (the worker's RGBA8, sRGB, top row first) in a placed square, each texel a
// sharp cell. common.wgsl is appended to this file (picture.rs).

struct Placement {
    origin_px: vec2<f32>,
    side_px: f32,
    // 1 when the target stores sRGB (the hardware encodes), 0 when we must encode.
    target_is_srgb: f32,
};

@group(0) @binding(0) var<uniform> placement: Placement;
@group(0) @binding(1) var picture: texture_2d<f32>;

@vertex
fn map_vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    return fullscreen_vertex(i);
}

@fragment
fn map_fs(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let cells = textureDimensions(picture).x;
    let cell = map_cell(position.xy, placement.origin_px, placement.side_px, cells);
    if cell.x < 0 {
        return vec4<f32>(0.0, 0.0, 0.0, 1.0);
    }
    // Texture rows run top to bottom; map rows bottom to top.
    let texel = vec2<i32>(cell.x, i32(cells) - 1 - cell.y);
    var rgb = textureLoad(picture, texel, 0).rgb;
    if placement.target_is_srgb > 0.5 {
        rgb = srgb_to_linear(rgb);
    }
    return vec4<f32>(rgb, 1.0);
}
