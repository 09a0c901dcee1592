//! The chaos map drawn straight from the GPU pendulums' storage buffer: one cell per pendulum of a
//! `columns × rows` grid, row 0 at the bottom (θb₀ up, like `twolinks map`'s PNG), placed in a
//! square of the target ([`MapPlacement`]). [`MapColouring::FlipTime`] colours the first flip
//! of either link through viridis on the log scale of `twolinks_colour::flip_time_fraction`
//! topped at [`MapRenderer::t_max_secs`], grey where neither link has flipped yet and
//! black where the energy bound says none ever will;
//! [`MapColouring::Angles`] colours the links' present angles from down
//! (`twolinks_colour::angle_colour`); [`MapColouring::Lyapunov`], for a map of the
//! [`MapQuantity::Lyapunov`] quantity, colours each pixel's finite-time Lyapunov exponent
//! `λ_T` through viridis, linear up to [`MapRenderer::lyapunov_top_per_sec`]
//! (`twolinks_colour::lyapunov_srgb8`), from the tangents the kernel steps beside the states.
//! Nothing is copied back to the CPU.
//!
//! [`GpuMap`] is the whole map: the grid of starts, its GPU pendulums and this drawing;
//! [`picture`] draws a map coloured on the CPU instead, for WebGL2.

mod layout;
pub mod picture;

pub use layout::{
    LEGEND_AXIS_BOTTOM_CSS, LEGEND_AXIS_LEFT_CSS, LEGEND_MIN_SIDE_CSS, LEGEND_PAD_CSS,
    LEGEND_STRIP_BELOW_CSS, LEGEND_STRIP_RIGHT_CSS, MapLayout, MapPlacement,
};

use crate::colour;
use crate::device::clearing_pass;
use crate::pendulums::{
    GpuPendulum, GpuPendulums, GpuTangent, ModelConstants, PENDULUM_WGSL, PendingCount,
    PendingPendulums, PendingTangents, PendulumsError, check_step, never_flips_constant,
};
use crate::wgsl::{WgslFile, WgslFiles};
use bytemuck::{Pod, Zeroable};
use thiserror::Error;
use twolinks_core::Model;
use twolinks_core::ensemble::{MapGravity, MapGrid, MapQuantity, can_flip};
use twolinks_core::lyapunov::time_unit_secs;
use wgpu::util::DeviceExt as _;

/// How a GPU map runs: its step, the flip time at the top of its colours, and whether its
/// gravity follows the tilt or is held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapRunSpec {
    /// The RK4 step, s.
    pub dt_secs: f64,
    /// The flip time drawn at the top of the colour map, s.
    pub t_max_secs: f32,
    /// Follow: every pixel is integrated and gravity may change. Hold: the energy bound's
    /// pixels are skipped and gravity is refused (a Lyapunov map skips none).
    pub gravity: MapGravity,
    /// What the pixels compute: the first flip time, or `λ_T` too (a tangent beside each
    /// state).
    pub quantity: MapQuantity,
}

/// What a GPU map refuses, or what its pendulums could not do.
#[derive(Debug, Error)]
pub enum MapError {
    /// The pendulums underneath could not be built, stepped or read.
    #[error(transparent)]
    Pendulums(#[from] PendulumsError),
    /// A map's grid that does not hold the GPU's pendulums.
    #[error("a {columns} × {rows} map does not fit {len} pendulums")]
    GridMismatch {
        /// Cells across.
        columns: u32,
        /// Cells down.
        rows: u32,
        /// Pendulums on the GPU.
        len: usize,
    },
    /// Gravity was changed on a map that holds its gravity.
    #[error("this map holds its gravity (its energy bound needs it constant): start a new map")]
    GravityHeld,
    /// Lyapunov exponents asked of a map that computes flip times.
    #[error(
        "this map computes flip times, not Lyapunov exponents: start one with the quantity \"lyapunov\""
    )]
    NotLyapunov,
}

/// What the map's colours say: the core's names, one enum from the core to the page.
pub use twolinks_core::ensemble::MapColouring;

/// The uniform block of `map.wgsl` (`Map`), 48 bytes.
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
#[repr(C)]
struct MapUniform {
    grid: [u32; 2],
    origin_px: [f32; 2],
    side_px: f32,
    t_max_secs: f32,
    target_is_srgb: f32,
    /// 0 flip time, 1 angles, 2 Lyapunov exponent.
    colouring: u32,
    theta_down_rad: f32,
    lyapunov_top_per_sec: f32,
    _pad: [f32; 2],
}

/// The uniform block `FlipColours` of `map.wgsl`, 144 bytes: the flip-time colouring's table,
/// twolinks-colour's constants (viridis's Horner coefficients, not yet, never), each colour
/// padded to a `vec4` as a uniform array's stride asks.
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
#[repr(C)]
struct FlipColoursUniform {
    viridis_coeffs: [[f32; 4]; 7],
    not_yet_srgb: [f32; 4],
    never_srgb: [f32; 4],
}

impl FlipColoursUniform {
    fn from_colour_maps() -> Self {
        let padded = |[r, g, b]: [f32; 3]| [r, g, b, 0.0];
        Self {
            viridis_coeffs: colour::VIRIDIS_COEFFS.map(padded),
            not_yet_srgb: padded(colour::NOT_YET_SRGB),
            never_srgb: padded(colour::NEVER_SRGB),
        }
    }
}

/// `map_fs`'s override constants, from Rust's: the pendulums' `NEVER_FLIPS` and the log scale
/// of `twolinks_colour::flip_time_fraction`.
pub fn map_constants() -> [(&'static str, f64); 3] {
    [
        never_flips_constant(),
        ("FLIP_TIME_DECADES", f64::from(colour::FLIP_TIME_DECADES)),
        ("LN_10", f64::from(std::f32::consts::LN_10)),
    ]
}

/// Draws the GPU pendulums' flip times into textures of one format.
pub struct MapRenderer {
    pipeline: wgpu::RenderPipeline,
    uniform: wgpu::Buffer,
    /// The flip-time colouring's table ([`FlipColoursUniform`]), written once.
    _flip_colours: wgpu::Buffer,
    /// One zero tangent, bound in place of the tangents of a map without them.
    _no_tangents: Option<wgpu::Buffer>,
    bind_group: wgpu::BindGroup,
    grid: [u32; 2],
    target_is_srgb: bool,
    /// The flip time at the top of the colour map (yellow), s; later flips are drawn in it too.
    pub t_max_secs: f32,
    /// The exponent at the top of the Lyapunov colours (yellow), s⁻¹:
    /// `LYAPUNOV_TOP_PER_SWING` per `τ` of the pendulums' tangents (0 without tangents).
    pub lyapunov_top_per_sec: f32,
}

impl MapRenderer {
    /// A map of `pendulums` read as `grid = [columns, rows]`, for targets of `format`.
    pub fn new(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        pendulums: &GpuPendulums,
        grid: [u32; 2],
        t_max_secs: f32,
    ) -> Result<Self, MapError> {
        let cells = u64::from(grid[0]) * u64::from(grid[1]);
        if grid.contains(&0) || cells != pendulums.len() as u64 {
            return Err(MapError::GridMismatch {
                columns: grid[0],
                rows: grid[1],
                len: pendulums.len(),
            });
        }
        let (pipeline, layout) = map_pipeline(
            device,
            "map",
            MAP_SHADER,
            &[
                wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Storage { read_only: true },
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                UNIFORM_BINDING,
                wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Storage { read_only: true },
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
            ],
            &map_constants(),
            format,
        );
        let flip_colours = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("flip colours"),
            contents: bytemuck::bytes_of(&FlipColoursUniform::from_colour_maps()),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("map uniform"),
            size: std::mem::size_of::<MapUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let no_tangents = pendulums.tangent_buffer().is_none().then(|| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("map without tangents"),
                contents: bytemuck::bytes_of(&GpuTangent::zeroed()),
                usage: wgpu::BufferUsages::STORAGE,
            })
        });
        let tangents = pendulums
            .tangent_buffer()
            .or(no_tangents.as_ref())
            .ok_or(MapError::NotLyapunov)?;
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("map"),
            layout: &layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniform.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: pendulums.pendulum_buffer().as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: flip_colours.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: tangents.as_entire_binding(),
                },
            ],
        });
        #[allow(clippy::cast_possible_truncation)] // the shader's f32
        let lyapunov_top_per_sec = pendulums.tangent_tau_secs().map_or(0.0, |tau_secs| {
            (colour::LYAPUNOV_TOP_PER_SWING / tau_secs) as f32
        });
        Ok(Self {
            pipeline,
            uniform,
            _flip_colours: flip_colours,
            _no_tangents: no_tangents,
            bind_group,
            grid,
            target_is_srgb: format.is_srgb(),
            t_max_secs,
            lyapunov_top_per_sec,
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
                MapColouring::Lyapunov => 2,
            },
            theta_down_rad: theta_down_rad as f32,
            lyapunov_top_per_sec: self.lyapunov_top_per_sec,
            _pad: [0.0; 2],
        };
        queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(&uniform));
    }

    /// Records the map's draw into `target`: the placed square, the rest cleared to black.
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
        let mut pass = clearing_pass(encoder, target, "map");
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// The map's shader: `map.wgsl`, then the Pendulum struct and `common.wgsl`.
pub const MAP_SHADER: WgslFiles<'static> = WgslFiles(&[
    ("map/map.wgsl", include_str!("map.wgsl")),
    PENDULUM_WGSL,
    MAP_COMMON_WGSL,
]);

/// A uniform buffer's binding.
const UNIFORM_BINDING: wgpu::BindingType = wgpu::BindingType::Buffer {
    ty: wgpu::BufferBindingType::Uniform,
    has_dynamic_offset: false,
    min_binding_size: None,
};

/// A map's pipeline: `files`' `map_vs` (the triangle over the target) and `map_fs` (given
/// `fragment_constants`), a uniform at binding 0 and `data` (the pendulums and the colours, or
/// the picture) from binding 1 on, all for the fragment stage; also its bind group layout.
pub(crate) fn map_pipeline(
    device: &wgpu::Device,
    label: &str,
    files: WgslFiles<'_>,
    data: &[wgpu::BindingType],
    fragment_constants: &[(&str, f64)],
    format: wgpu::TextureFormat,
) -> (wgpu::RenderPipeline, wgpu::BindGroupLayout) {
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(&files.label()),
        source: wgpu::ShaderSource::Wgsl(files.source().into()),
    });
    let entry = |binding: u32, ty: wgpu::BindingType| wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty,
        count: None,
    };
    let entries: Vec<wgpu::BindGroupLayoutEntry> = std::iter::once(UNIFORM_BINDING)
        .chain(data.iter().copied())
        .zip(0..)
        .map(|(ty, binding)| entry(binding, ty))
        .collect();
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &entries,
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
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: fragment_constants,
                ..Default::default()
            },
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

/// What both map shaders (this one and [`picture`]'s) share: the triangle over the
/// target, sRGB decoding and the angle colouring.
pub const MAP_COMMON_WGSL: WgslFile<'static> = ("map/common.wgsl", include_str!("common.wgsl"));

/// The chaos map on the GPU: an `N × N` grid of starts at rest ([`MapGrid`]), integrated by
/// the compute kernel, drawn by [`MapRenderer`]. Under [`MapGravity::Follow`] a change of
/// gravity acts on every pixel's pendulum from its next step; under [`MapGravity::Hold`] the
/// starts the energy bound proves can never flip are not integrated at all, and gravity stays.
pub struct GpuMap {
    pendulums: GpuPendulums,
    renderer: MapRenderer,
    grid: MapGrid,
    never_flipping: usize,
    dt_secs: f64,
    gravity: MapGravity,
    quantity: MapQuantity,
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

impl GpuMap {
    /// The map of `grid` under `model` (its gravity), run as `spec` says, for targets of
    /// `format`.
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        format: wgpu::TextureFormat,
        model: &Model,
        grid: MapGrid,
        spec: MapRunSpec,
    ) -> Result<Self, MapError> {
        let MapRunSpec {
            dt_secs,
            t_max_secs,
            gravity,
            quantity,
        } = spec;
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
                let integrated = gravity == MapGravity::Follow
                    || quantity == MapQuantity::Lyapunov
                    || can_flip(model, x);
                if integrated {
                    GpuPendulum::start(state, theta_down)
                } else {
                    never_flipping += 1;
                    GpuPendulum::never_flipping(state)
                }
            })
            .collect();
        let pendulums = match quantity {
            MapQuantity::FlipTime => {
                GpuPendulums::from_pendulums(device, queue, &constants, &start)?
            }
            MapQuantity::Lyapunov => GpuPendulums::with_tangents(
                device,
                queue,
                &constants,
                &start,
                time_unit_secs(model),
            )?,
        };
        let side = u32::try_from(grid.size()).unwrap_or(u32::MAX);
        let renderer = MapRenderer::new(device, format, &pendulums, [side, side], t_max_secs)?;
        Ok(Self {
            pendulums,
            renderer,
            grid,
            never_flipping,
            dt_secs,
            gravity,
            quantity,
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

    /// Starts the energy bound proves can never flip (drawn black, never integrated); none
    /// while gravity follows the tilt.
    pub fn never_flipping(&self) -> usize {
        self.never_flipping
    }

    /// Whether the map's gravity follows the tilt or is held.
    pub fn gravity_mode(&self) -> MapGravity {
        self.gravity
    }

    /// What the map's pixels compute.
    pub fn quantity(&self) -> MapQuantity {
        self.quantity
    }

    /// Whether the map can be drawn in `colouring`: the Lyapunov colouring needs a
    /// [`MapQuantity::Lyapunov`] map.
    pub fn check_colouring(&self, colouring: MapColouring) -> Result<(), MapError> {
        if colouring == MapColouring::Lyapunov && self.quantity != MapQuantity::Lyapunov {
            return Err(MapError::NotLyapunov);
        }
        Ok(())
    }

    /// The exponent at the top of the Lyapunov colours, s⁻¹ (0 for a flip-time map).
    pub fn lyapunov_top_per_sec(&self) -> f32 {
        self.renderer.lyapunov_top_per_sec
    }

    /// Starts reading back every pixel's tangent (its `λ_T` by
    /// [`GpuTangent::lyapunov_per_sec`]), at `j·N + i`; refused for a flip-time map.
    pub fn start_tangent_read(&self) -> Result<PendingTangents, MapError> {
        if self.quantity != MapQuantity::Lyapunov {
            return Err(MapError::NotLyapunov);
        }
        Ok(self.pendulums.start_tangent_read(0..self.pendulums.len())?)
    }

    /// Starts reading back pixel `(i, j)`'s tangent (column i, row j); refused for a
    /// flip-time map.
    pub fn start_pixel_tangent_read(
        &self,
        i: usize,
        j: usize,
    ) -> Result<PendingTangents, MapError> {
        if self.quantity != MapQuantity::Lyapunov {
            return Err(MapError::NotLyapunov);
        }
        let size = self.grid.size();
        let index = j * size + i;
        if i >= size || j >= size {
            return Err(MapError::Pendulums(PendulumsError::OutOfRange {
                start: index,
                end: index + 1,
                len: size * size,
            }));
        }
        Ok(self.pendulums.start_tangent_read(index..index + 1)?)
    }

    /// Gravity from each pixel's next step on, m/s²: down turns with it the short way, so
    /// every pixel's angle from down follows the present down. Refused when the map holds
    /// its gravity (a change equal to the gravity in force is not a change).
    pub fn set_gravity(&mut self, gravity_mps2: [f64; 2]) -> Result<(), MapError> {
        if gravity_mps2 == self.pendulums.constants().gravity_mps2 {
            return Ok(());
        }
        if self.gravity == MapGravity::Hold {
            return Err(MapError::GravityHeld);
        }
        Ok(self.pendulums.set_gravity(gravity_mps2)?)
    }

    /// Brings the map towards `target_secs` within `budget` pendulum-steps (the frame's share
    /// of the GPU): the band furthest behind first, each by as many steps as it needs or the
    /// budget affords. At least one step of one band is taken while any is behind, so a tiny
    /// budget still moves. Returns the pendulum-steps submitted.
    pub fn advance(&mut self, budget: u64, target_secs: f64) -> Result<u64, MapError> {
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
            self.pendulums
                .step_range(range.clone(), steps, self.dt_secs, t)?;
            self.bands[band].1 = t + f64::from(steps) * self.dt_secs;
            let cost = u64::from(steps) * len;
            done += cost;
            left = left.saturating_sub(cost);
        }
    }

    /// Starts reading back pixel `(i, j)`'s pendulum (column i, row j).
    pub fn start_pixel_read(&self, i: usize, j: usize) -> Result<PendingPendulums, MapError> {
        let size = self.grid.size();
        if i >= size || j >= size {
            return Err(MapError::Pendulums(PendulumsError::OutOfRange {
                start: j * size + i,
                end: j * size + i + 1,
                len: size * size,
            }));
        }
        let index = j * size + i;
        Ok(self.pendulums.start_read(index..index + 1)?)
    }

    /// Starts reading back how many pixels have flipped.
    pub fn start_flipped_count_read(&self) -> PendingCount {
        self.pendulums.start_flipped_count_read()
    }

    /// A second drawing of this map for targets of `format` (an export's offscreen texture),
    /// with the same colour scale.
    pub fn renderer_for(
        &self,
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
    ) -> Result<MapRenderer, MapError> {
        let side = u32::try_from(self.grid.size()).unwrap_or(u32::MAX);
        MapRenderer::new(
            device,
            format,
            &self.pendulums,
            [side, side],
            self.renderer.t_max_secs,
        )
    }

    /// θ_down as the drawing's angle colouring uses it, rad.
    pub fn down_rad(&self) -> f64 {
        self.pendulums.down_rad()
    }

    /// Uploads this frame's drawing parameters.
    pub fn prepare(&self, queue: &wgpu::Queue, placement: MapPlacement, colouring: MapColouring) {
        self.renderer
            .prepare(queue, placement, colouring, self.pendulums.down_rad());
    }

    /// Records the map's draw into `target`.
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
        self.renderer.encode(encoder, target);
    }

    /// The pendulums (tests read them back whole).
    pub fn pendulums(&self) -> &GpuPendulums {
        &self.pendulums
    }
}
