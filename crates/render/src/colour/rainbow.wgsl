// matplotlib's 'rainbow' colour map (the seed's cmap), twolinks_colour::rainbow's formula; its
// constants are Rust's, set when a pipeline is made (colour::rainbow_constants).
override RAINBOW_RED_SLOPE: f32;
override RAINBOW_RED_OFFSET: f32;
override RAINBOW_GREEN_RATE_RAD: f32;
override RAINBOW_BLUE_RATE_RAD: f32;

fn rainbow(x: f32) -> vec3<f32> {
    let u = clamp(x, 0.0, 1.0);
    let c = vec3<f32>(
        abs(RAINBOW_RED_SLOPE * u + RAINBOW_RED_OFFSET),
        sin(RAINBOW_GREEN_RATE_RAD * u),
        cos(RAINBOW_BLUE_RATE_RAD * u),
    );
    return clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
}
