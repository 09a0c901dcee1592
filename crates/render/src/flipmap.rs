//! The flip-time map drawn straight from the ensemble's storage buffer: one cell per pendulum
//! of a `columns × rows` grid (row 0 at the top), coloured by the first flip of either link
//! through [`crate::colour::viridis`] from 0 to [`FlipMapRenderer::t_max_secs`], black where
//! neither link has flipped. Nothing is copied back to the CPU.

use crate::ensemble::{EnsembleError, GpuEnsemble, PENDULUM_WGSL};
use crate::gpu::Viewport;
use bytemuck::{Pod, Zeroable};

/// The uniform block of `flipmap.wgsl` (`Map`), 32 bytes.
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
#[repr(C)]
struct MapUniform {
    grid: [u32; 2],
    viewport_px: [f32; 2],
    t_max_secs: f32,
    target_is_srgb: f32,
    _pad: [f32; 2],
}

/// Draws an ensemble's flip times into textures of one format.
pub struct FlipMapRenderer {
    pipeline: wgpu::RenderPipeline,
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    grid: [u32; 2],
    target_is_srgb: bool,
    /// The flip time at the top of the colour map (yellow), s; later flips are drawn in it too.
    pub t_max_secs: f32,
}

impl FlipMapRenderer {
    /// A map of `ensemble` read as `grid = [columns, rows]`, for targets of `format`.
    pub fn new(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        ensemble: &GpuEnsemble,
        grid: [u32; 2],
        t_max_secs: f32,
    ) -> Result<Self, EnsembleError> {
        let cells = u64::from(grid[0]) * u64::from(grid[1]);
        if grid.contains(&0) || cells != ensemble.len() as u64 {
            return Err(EnsembleError::GridMismatch {
                columns: grid[0],
                rows: grid[1],
                len: ensemble.len(),
            });
        }
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("flipmap.wgsl"),
            source: wgpu::ShaderSource::Wgsl(flip_map_shader_source().into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("flip map"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Storage { read_only: true },
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("flip map"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("flip map"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("map_vs"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("map_fs"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("flip map uniform"),
            size: std::mem::size_of::<MapUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("flip map"),
            layout: &layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniform.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: ensemble.pendulum_buffer().as_entire_binding(),
                },
            ],
        });
        Ok(Self {
            pipeline,
            uniform,
            bind_group,
            grid,
            target_is_srgb: format.is_srgb(),
            t_max_secs,
        })
    }

    /// Uploads the frame's uniform for a target of `viewport`.
    #[allow(clippy::cast_precision_loss)] // pixel sizes fit f32
    pub fn prepare(&self, queue: &wgpu::Queue, viewport: Viewport) {
        let uniform = MapUniform {
            grid: self.grid,
            viewport_px: [viewport.width_px as f32, viewport.height_px as f32],
            t_max_secs: self.t_max_secs,
            target_is_srgb: if self.target_is_srgb { 1.0 } else { 0.0 },
            _pad: [0.0; 2],
        };
        queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(&uniform));
    }

    /// Records the map's draw into `target`, covering all of it.
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("flip map"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// The map's shader: viridis written from the Rust one, the pendulum struct, `flipmap.wgsl`.
pub fn flip_map_shader_source() -> String {
    [
        crate::colour::viridis_wgsl(),
        PENDULUM_WGSL,
        include_str!("shaders/flipmap.wgsl"),
    ]
    .concat()
}
