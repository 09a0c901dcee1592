//! The chaos map drawn straight from the ensemble's storage buffer: one cell per pendulum of a
//! `columns × rows` grid, row 0 at the bottom (θb₀ up, like `twolinks map`'s PNG), placed in a
//! square of the target ([`MapPlacement`]). [`MapColouring::FlipTime`] colours the first flip
//! of either link through viridis from 0 to [`FlipMapRenderer::t_max_secs`], black where
//! neither link has flipped or the energy bound says none ever will;
//! [`MapColouring::Angles`] colours the links' present angles from down
//! (`twolinks_colour::angle_colour`). Nothing is copied back to the CPU.
//!
//! [`GpuFlipMap`] is the whole map: the grid of starts, its ensemble and this drawing.

use crate::ensemble::{
    EnsembleError, GpuEnsemble, GpuPendulum, ModelConstants, check_step, pendulum_wgsl,
};
use crate::ensemble::{PendingCount, PendingPendulums};
use crate::gpu::Viewport;
use bytemuck::{Pod, Zeroable};
use twolinks_core::Model;
use twolinks_core::ensemble::{MapGrid, can_flip};

/// Where the map lies on the target: a square, device px from the top-left.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapPlacement {
    /// The square's top-left corner, px.
    pub origin_px: [f32; 2],
    /// Its side, px.
    pub side_px: f32,
}

impl MapPlacement {
    /// The largest square centred in `viewport`.
    #[allow(clippy::cast_precision_loss)] // pixel sizes fit f32
    pub fn centred(viewport: Viewport) -> Self {
        let (w, h) = (viewport.width_px as f32, viewport.height_px as f32);
        let side_px = w.min(h);
        Self {
            origin_px: [0.5 * (w - side_px), 0.5 * (h - side_px)],
            side_px,
        }
    }
}

/// What the map's colours say.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapColouring {
    /// Time to the first flip, viridis; black for none.
    FlipTime,
    /// The links' present angles from down.
    Angles,
}

/// The uniform block of `flipmap.wgsl` (`Map`), 48 bytes.
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
#[repr(C)]
struct MapUniform {
    grid: [u32; 2],
    origin_px: [f32; 2],
    side_px: f32,
    t_max_secs: f32,
    target_is_srgb: f32,
    /// 0 flip time, 1 angles.
    colouring: u32,
    theta_down_rad: f32,
    _pad: [f32; 3],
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
        let (pipeline, layout) = map_pipeline(
            device,
            "flip map",
            flip_map_shader_source(),
            wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only: true },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            format,
        );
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

    /// Uploads the frame's uniform: the map in `placement`, coloured by `colouring`, with
    /// straight down along `theta_down_rad` (for the angles).
    #[allow(clippy::cast_possible_truncation)] // an angle in f32, as the kernel has it
    pub fn prepare(
        &self,
        queue: &wgpu::Queue,
        placement: MapPlacement,
        colouring: MapColouring,
        theta_down_rad: f64,
    ) {
        let uniform = MapUniform {
            grid: self.grid,
            origin_px: placement.origin_px,
            side_px: placement.side_px,
            t_max_secs: self.t_max_secs,
            target_is_srgb: if self.target_is_srgb { 1.0 } else { 0.0 },
            colouring: match colouring {
                MapColouring::FlipTime => 0,
                MapColouring::Angles => 1,
            },
            theta_down_rad: theta_down_rad as f32,
            _pad: [0.0; 3],
        };
        queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(&uniform));
    }

    /// Records the map's draw into `target`: the placed square, the rest cleared to black.
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
        let mut pass = crate::gpu::clearing_pass(encoder, target, "flip map");
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// The map's shader: viridis written from the Rust one, the pendulum struct, `flipmap.wgsl`.
pub fn flip_map_shader_source() -> String {
    [
        crate::colour::viridis_wgsl(),
        &pendulum_wgsl(),
        MAP_COMMON_WGSL,
        shader!("flipmap.wgsl"),
    ]
    .concat()
}

/// A map's pipeline: `source`'s `map_vs` (the triangle over the target) and `map_fs`, a uniform
/// at binding 0 and `data` (the pendulums, or the picture) at binding 1, both for the fragment
/// stage; also its bind group layout.
pub(crate) fn map_pipeline(
    device: &wgpu::Device,
    label: &str,
    source: String,
    data: wgpu::BindingType,
    format: wgpu::TextureFormat,
) -> (wgpu::RenderPipeline, wgpu::BindGroupLayout) {
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let entry = |binding: u32, ty: wgpu::BindingType| wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty,
        count: None,
    };
    let uniform = wgpu::BindingType::Buffer {
        ty: wgpu::BufferBindingType::Uniform,
        has_dynamic_offset: false,
        min_binding_size: None,
    };
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[entry(0, uniform), entry(1, data)],
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[Some(&layout)],
        immediate_size: 0,
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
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
    (pipeline, layout)
}

/// What both map shaders (this one and [`crate::picture`]'s) share: the triangle over the
/// target, sRGB decoding and the angle colouring.
pub const MAP_COMMON_WGSL: &str = shader!("map-common.wgsl");

/// The chaos map on the GPU: an `N × N` grid of starts at rest ([`MapGrid`]), integrated by
/// the compute kernel, drawn by [`FlipMapRenderer`]. Starts the energy bound proves can never
/// flip under the map's gravity are not integrated at all; gravity is constant for one map
/// (the page starts a new map when it moves).
pub struct GpuFlipMap {
    ensemble: GpuEnsemble,
    renderer: FlipMapRenderer,
    grid: MapGrid,
    never_flipping: usize,
    dt_secs: f64,
    /// Bands of whole rows (pendulum ranges) and each one's time, s.
    bands: Vec<(std::ops::Range<u32>, f64)>,
}

/// Whole rows of a `side`-cell map in bands of at most `pendulums` (one row at least).
fn bands(side: u32, pendulums: u32) -> Vec<(std::ops::Range<u32>, f64)> {
    let rows_per_band = (pendulums / side).max(1);
    (0..side.div_ceil(rows_per_band))
        .map(|b| {
            let rows = b * rows_per_band..((b + 1) * rows_per_band).min(side);
            (rows.start * side..rows.end * side, 0.0)
        })
        .collect()
}

/// Pendulums per band at most: a software GPU steps one band in a few ms, so a frame's budget
/// can be kept however large the map.
pub const BAND_PENDULUMS: u32 = 65_536;

impl GpuFlipMap {
    /// The map of `grid` under `model` (its gravity), stepped by `dt_secs`, for targets of
    /// `format`, flip times coloured up to `t_max_secs`.
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        format: wgpu::TextureFormat,
        model: &Model,
        grid: MapGrid,
        dt_secs: f64,
        t_max_secs: f32,
    ) -> Result<Self, EnsembleError> {
        check_step(dt_secs)?;
        let constants = ModelConstants::of(model);
        let theta_down = constants.theta_down_rad();
        let mut never_flipping = 0;
        let start: Vec<GpuPendulum> = grid
            .starts()
            .iter()
            .map(|x| {
                #[allow(clippy::cast_possible_truncation)] // the kernel's f32
                let state = x.map(|v| v as f32);
                if can_flip(model, x) {
                    GpuPendulum::start(state, theta_down)
                } else {
                    never_flipping += 1;
                    GpuPendulum::never_flipping(state)
                }
            })
            .collect();
        let ensemble = GpuEnsemble::from_pendulums(device, queue, &constants, &start)?;
        let side = u32::try_from(grid.size()).unwrap_or(u32::MAX);
        let renderer = FlipMapRenderer::new(device, format, &ensemble, [side, side], t_max_secs)?;
        Ok(Self {
            ensemble,
            renderer,
            grid,
            never_flipping,
            dt_secs,
            bands: bands(side, BAND_PENDULUMS),
        })
    }

    /// The grid of starts.
    pub fn grid(&self) -> MapGrid {
        self.grid
    }

    /// Map time, s: every pixel has reached it (bands may be up to one frame's steps ahead).
    pub fn time_secs(&self) -> f64 {
        self.bands
            .iter()
            .map(|(_, t)| *t)
            .fold(f64::INFINITY, f64::min)
    }

    /// Bands the map is stepped in.
    pub fn bands(&self) -> usize {
        self.bands.len()
    }

    /// Steps the map in bands of at most `pendulums` (whole rows, at least one) instead of
    /// [`BAND_PENDULUMS`]; only before the first step, since bands keep their own times.
    pub fn set_band_pendulums(&mut self, pendulums: u32) {
        if self.bands.iter().all(|(_, t)| *t == 0.0) {
            let side = u32::try_from(self.grid.size()).unwrap_or(u32::MAX);
            self.bands = bands(side, pendulums);
        }
    }

    /// The fixed step, s.
    pub fn dt_secs(&self) -> f64 {
        self.dt_secs
    }

    /// Starts the energy bound proves can never flip (drawn black, never integrated).
    pub fn never_flipping(&self) -> usize {
        self.never_flipping
    }

    /// Brings the map towards `target_secs` within `budget` pendulum-steps (the frame's share
    /// of the GPU): the band furthest behind first, each by as many steps as it needs or the
    /// budget affords. At least one step of one band is taken while any is behind, so a tiny
    /// budget still moves. Returns the pendulum-steps submitted.
    pub fn advance(&mut self, budget: u64, target_secs: f64) -> Result<u64, EnsembleError> {
        let mut left = budget;
        let mut done = 0_u64;
        loop {
            let Some((band, (range, t))) = self
                .bands
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.1.total_cmp(&b.1.1))
                .map(|(k, band)| (k, band.clone()))
            else {
                return Ok(done);
            };
            let behind_steps = ((target_secs - t) / self.dt_secs - 0.5).ceil();
            if behind_steps < 1.0 {
                return Ok(done);
            }
            let len = u64::from(range.end - range.start);
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // ≥ 1, capped
            let needed = behind_steps.min(f64::from(u32::MAX)) as u64;
            let affordable = if done == 0 {
                (left / len).max(1)
            } else {
                left / len
            };
            let steps = needed.min(affordable);
            if steps == 0 {
                return Ok(done);
            }
            let steps = u32::try_from(steps).unwrap_or(u32::MAX);
            self.ensemble
                .step_range(range.clone(), steps, self.dt_secs, t)?;
            self.bands[band].1 = t + f64::from(steps) * self.dt_secs;
            let cost = u64::from(steps) * len;
            done += cost;
            left = left.saturating_sub(cost);
        }
    }

    /// Starts reading back pixel `(i, j)`'s pendulum (column i, row j).
    pub fn start_pixel_read(&self, i: usize, j: usize) -> Result<PendingPendulums, EnsembleError> {
        let size = self.grid.size();
        if i >= size || j >= size {
            return Err(EnsembleError::OutOfRange {
                start: j * size + i,
                end: j * size + i + 1,
                len: size * size,
            });
        }
        let index = j * size + i;
        self.ensemble.start_read(index..index + 1)
    }

    /// Starts reading back how many pixels have flipped.
    pub fn start_flipped_count_read(&self) -> PendingCount {
        self.ensemble.start_flipped_count_read()
    }

    /// Uploads this frame's drawing parameters.
    pub fn prepare(&self, queue: &wgpu::Queue, placement: MapPlacement, colouring: MapColouring) {
        let theta_down = self.ensemble.constants().theta_down_rad();
        self.renderer
            .prepare(queue, placement, colouring, theta_down);
    }

    /// Records the map's draw into `target`.
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
        self.renderer.encode(encoder, target);
    }

    /// The ensemble (tests read it back whole).
    pub fn ensemble(&self) -> &GpuEnsemble {
        &self.ensemble
    }
}
