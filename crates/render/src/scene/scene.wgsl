// The TwoLinks picture: a procedural starfield, then antialiased capsules (links, pivots,
// the gravity arrow) and the rainbow trace, all as quads shaded by their distance to a segment.
// Positions reach the vertex stage in device pixels (y down) or, for the trace, in metres.

struct Frame {
    viewport_px: vec2<f32>,
    origin_px: vec2<f32>,
    px_per_m: f32,
    device_pixel_ratio: f32,
    // Simulated times of the oldest and newest trace points, s.
    t_oldest_secs: f32,
    t_newest_secs: f32,
    // Radius of the trace at its oldest and newest points, px.
    trace_radius_px: vec2<f32>,
    // 1 when the target stores sRGB (the hardware encodes), 0 when we must encode.
    target_is_srgb: f32,
    _pad: f32,
};

@group(0) @binding(0) var<uniform> frame: Frame;

// Half a pixel of feather on each edge: coverage from the signed distance in pixels.
const FEATHER_PX: f32 = 1.0;

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let low = c / 12.92;
    let high = pow((c + 0.055) / 1.055, vec3<f32>(2.4));
    return select(high, low, c <= vec3<f32>(0.04045));
}

// Colours are authored in sRGB; premultiplied alpha out.
fn output(rgb_srgb: vec3<f32>, alpha: f32) -> vec4<f32> {
    var rgb = rgb_srgb;
    if (frame.target_is_srgb > 0.5) {
        rgb = srgb_to_linear(rgb_srgb);
    }
    return vec4<f32>(rgb * alpha, alpha);
}

fn px_to_clip(p: vec2<f32>) -> vec4<f32> {
    let ndc = vec2<f32>(p.x / frame.viewport_px.x * 2.0 - 1.0, 1.0 - p.y / frame.viewport_px.y * 2.0);
    return vec4<f32>(ndc, 0.0, 1.0);
}

// ---- Background: a deterministic starfield over a deep-blue gradient.

struct BackgroundOut {
    @builtin(position) position: vec4<f32>,
};

@vertex
fn background_vs(@builtin(vertex_index) index: u32) -> BackgroundOut {
    // One triangle that covers the viewport.
    let corner = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: BackgroundOut;
    out.position = vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0);
    return out;
}

fn hash2(cell: vec2<f32>) -> vec3<f32> {
    // Integer-free hash (WebGL2 has no reliable u32 overflow semantics in every driver).
    var p3 = fract(vec3<f32>(cell.x, cell.y, cell.x) * vec3<f32>(0.1031, 0.1030, 0.0973));
    p3 = p3 + dot(p3, p3.yxz + 33.33);
    return fract((p3.xxy + p3.yzz) * p3.zyx);
}

fn star_layer(p_css: vec2<f32>, cell_css: f32, density: f32, radius_css: f32) -> f32 {
    let cell = floor(p_css / cell_css);
    let h = hash2(cell + vec2<f32>(cell_css * 7.0, 0.0));
    if (h.z > density) {
        return 0.0;
    }
    let centre = (cell + 0.15 + 0.7 * h.xy) * cell_css;
    let distance_px = length(p_css - centre) * frame.device_pixel_ratio;
    let radius_px = radius_css * frame.device_pixel_ratio * (0.5 + h.x);
    let brightness = 0.35 + 0.65 * fract(h.y * 13.7);
    return brightness * clamp(radius_px - distance_px + 0.5, 0.0, 1.0);
}

@fragment
fn background_fs(in: BackgroundOut) -> @location(0) vec4<f32> {
    let p_css = in.position.xy / frame.device_pixel_ratio;
    let height = in.position.y / frame.viewport_px.y;
    let sky = mix(vec3<f32>(0.016, 0.024, 0.063), vec3<f32>(0.043, 0.035, 0.102), height);
    let stars = star_layer(p_css, 29.0, 0.22, 0.7)
        + star_layer(p_css, 71.0, 0.35, 1.1)
        + star_layer(p_css, 157.0, 0.5, 1.6);
    let star_tint = vec3<f32>(0.86, 0.9, 1.0);
    return output(min(sky + stars * star_tint, vec3<f32>(1.0)), 1.0);
}

// ---- Capsules: a segment p0–p1 of radius r, in device pixels.

struct CapsuleIn {
    @location(0) p0_px: vec2<f32>,
    @location(1) p1_px: vec2<f32>,
    @location(2) radius_px: f32,
    @location(3) colour: vec4<f32>,
};

struct CapsuleOut {
    @builtin(position) position: vec4<f32>,
    @location(0) local_px: vec2<f32>,
    @location(1) @interpolate(flat) half_length_px: f32,
    @location(2) @interpolate(flat) radius_px: f32,
    @location(3) colour: vec4<f32>,
};

// Corner `index` (0..6, two triangles) of the quad around a capsule, in its own frame:
// x along the segment from its midpoint, y across.
fn quad_corner(index: u32) -> vec2<f32> {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    return corners[index];
}

fn capsule_vertex(index: u32, p0: vec2<f32>, p1: vec2<f32>, radius_px: f32, colour: vec4<f32>) -> CapsuleOut {
    let axis = p1 - p0;
    let length_px = length(axis);
    let along = select(vec2<f32>(1.0, 0.0), axis / length_px, length_px > 1e-4);
    let across = vec2<f32>(-along.y, along.x);
    let half_length = 0.5 * length_px;
    let extent = radius_px + FEATHER_PX;
    let corner = quad_corner(index);
    let local = vec2<f32>(corner.x * (half_length + extent), corner.y * extent);
    var out: CapsuleOut;
    out.position = px_to_clip(0.5 * (p0 + p1) + local.x * along + local.y * across);
    out.local_px = local;
    out.half_length_px = half_length;
    out.radius_px = radius_px;
    out.colour = colour;
    return out;
}

@vertex
fn capsule_vs(@builtin(vertex_index) index: u32, capsule: CapsuleIn) -> CapsuleOut {
    return capsule_vertex(index, capsule.p0_px, capsule.p1_px, capsule.radius_px, capsule.colour);
}

@fragment
fn capsule_fs(in: CapsuleOut) -> @location(0) vec4<f32> {
    let nearest = vec2<f32>(clamp(in.local_px.x, -in.half_length_px, in.half_length_px), 0.0);
    let distance_px = length(in.local_px - nearest);
    let coverage = clamp(in.radius_px - distance_px + 0.5, 0.0, 1.0);
    if (coverage <= 0.0) {
        discard;
    }
    return output(in.colour.rgb, in.colour.a * coverage);
}

// ---- The trace: consecutive points of the GPU ring (x m, y m, simulated t s) arrive as two instance attributes, the same buffer bound twice one point apart.

struct TraceIn {
    @location(0) p0: vec3<f32>,
    @location(1) p1: vec3<f32>,
};

// `rainbow(x)`, matplotlib's 'rainbow' colour map, is colour/rainbow.wgsl, appended to this
// source; its constants are the Rust map's.

fn metres_to_px(p_m: vec2<f32>) -> vec2<f32> {
    return frame.origin_px + vec2<f32>(p_m.x, -p_m.y) * frame.px_per_m;
}

@vertex
fn trace_vs(@builtin(vertex_index) index: u32, segment: TraceIn) -> CapsuleOut {
    // Age fraction: 0 at the oldest point, 1 at the newest; hue and width follow it.
    let span_secs = max(frame.t_newest_secs - frame.t_oldest_secs, 1e-6);
    let t_secs = 0.5 * (segment.p0.z + segment.p1.z);
    let age = clamp((t_secs - frame.t_oldest_secs) / span_secs, 0.0, 1.0);
    let radius_px = mix(frame.trace_radius_px.x, frame.trace_radius_px.y, age);
    let colour = vec4<f32>(rainbow(age), 1.0);
    return capsule_vertex(index, metres_to_px(segment.p0.xy), metres_to_px(segment.p1.xy), radius_px, colour);
}
