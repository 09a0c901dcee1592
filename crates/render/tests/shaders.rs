//! The shaders as the WebGL2 build compiles them in the page: naga (wgpu's own) parses each
//! source as it ships, sets the override constants Rust gives each entry point, and writes
//! GLSL ES 3.00, as wgpu's GL backend does. What runs only where there is compute (the
//! kernels, and the GPU map drawn from their storage buffer; WebGPU and Vulkan) is checked to
//! take its constants too.

use naga::back::glsl;
use naga::valid::{Capabilities, ValidationFlags, Validator};
use naga::{Module, ShaderStage};
use twolinks_render::butterfly::gpu::{butterfly_constants, butterfly_shader_source};
use twolinks_render::colour::rainbow_constants;
use twolinks_render::map::picture::picture_shader_source;
use twolinks_render::map::{map_constants, map_shader_source};
use twolinks_render::pendulums::{step_constants, step_shader_source};
use twolinks_render::scene::scene_shader_source;

/// One stage to translate: the shader's name, its source, the entry point, its constants.
type Stage<'a> = (
    &'a str,
    &'a str,
    (ShaderStage, &'a str),
    &'a [(&'a str, f64)],
);

fn parse(name: &str, source: &str) -> Module {
    naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)))
}

/// `entry` of `source` with `constants` set, validated; its GLSL ES 3.00 when `to_glsl`.
fn compile(
    name: &str,
    source: &str,
    (stage, entry): (ShaderStage, &str),
    constants: &[(&str, f64)],
    to_glsl: bool,
) -> Option<String> {
    let module = parse(name, source);
    let info = Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    let constants: naga::back::PipelineConstants = constants
        .iter()
        .map(|(key, value)| ((*key).to_owned(), *value))
        .collect();
    let (module, info) = naga::back::pipeline_constants::process_overrides(
        &module,
        &info,
        Some((stage, entry)),
        &constants,
    )
    .unwrap_or_else(|e| panic!("{name} {entry}: {e}"));
    if !to_glsl {
        return None;
    }
    let options = glsl::Options {
        version: glsl::Version::Embedded {
            version: 300,
            is_webgl: true,
        },
        ..Default::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: stage,
        entry_point: entry.to_owned(),
        multiview: None,
    };
    let mut glsl_text = String::new();
    glsl::Writer::new(
        &mut glsl_text,
        &module,
        &info,
        &options,
        &pipeline,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .and_then(|mut writer| writer.write().map(|_| ()))
    .unwrap_or_else(|e| panic!("{name} {entry}: {e}"));
    Some(glsl_text)
}

#[test]
fn every_stage_webgl2_draws_with_translates_to_glsl_es_with_its_override_constants() {
    use ShaderStage::{Fragment, Vertex};
    let rainbow = rainbow_constants();
    let scene = scene_shader_source();
    let stages: &[Stage<'_>] = &[
        ("scene", &scene, (Vertex, "background_vs"), &[]),
        ("scene", &scene, (Fragment, "background_fs"), &[]),
        ("scene", &scene, (Vertex, "capsule_vs"), &[]),
        ("scene", &scene, (Fragment, "capsule_fs"), &[]),
        ("scene", &scene, (Vertex, "trace_vs"), &rainbow),
    ];
    let picture = picture_shader_source();
    let pictures: &[Stage<'_>] = &[
        ("picture", &picture, (Vertex, "map_vs"), &[]),
        ("picture", &picture, (Fragment, "map_fs"), &[]),
    ];
    for (name, source, entry, constants) in stages.iter().chain(pictures) {
        let glsl_text = compile(name, source, *entry, constants, true).expect("a GLSL stage");
        assert!(
            glsl_text.starts_with("#version 300 es"),
            "{name} {}",
            entry.1
        );
    }
}

#[test]
fn a_stage_missing_one_of_its_constants_is_refused_by_name() {
    let scene = scene_shader_source();
    let module = parse("scene", &scene);
    let info = Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .expect("valid");
    let some: naga::back::PipelineConstants = rainbow_constants()[1..]
        .iter()
        .map(|(key, value)| ((*key).to_owned(), *value))
        .collect();
    let error = naga::back::pipeline_constants::process_overrides(
        &module,
        &info,
        Some((ShaderStage::Vertex, "trace_vs")),
        &some,
    )
    .expect_err("refused");
    assert!(error.to_string().contains("RAINBOW_RED_SLOPE"), "{error}");
}

#[test]
fn the_kernels_and_the_gpu_map_take_their_override_constants() {
    use ShaderStage::{Compute, Fragment, Vertex};
    let (step, copies, map) = (
        step_shader_source(),
        butterfly_shader_source(),
        map_shader_source(),
    );
    let stages: &[Stage<'_>] = &[
        (
            "step",
            &step,
            (Compute, "step_pendulums"),
            &step_constants(),
        ),
        (
            "copies",
            &copies,
            (Compute, "draw_copies"),
            &butterfly_constants(),
        ),
        ("map", &map, (Vertex, "map_vs"), &[]),
        ("map", &map, (Fragment, "map_fs"), &map_constants()),
    ];
    for (name, source, entry, constants) in stages {
        compile(name, source, *entry, constants, false);
    }
}
