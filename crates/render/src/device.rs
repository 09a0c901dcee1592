//! The GPU itself, for every feature alike: the instance for this build's backends, the
//! adapter and the limits a device asks for on each backend, a canvas surface configured for
//! it, and how a lost device is reported. Nothing here knows what is drawn.

use crate::error::RenderError;
use crate::view::Viewport;
use std::sync::{Arc, Mutex};

/// The instance for the backends this build carries. A browser build carries one (the page
/// loads the WebGPU build only where `navigator.gpu` gave an adapter, the WebGL2 build
/// otherwise); a build with both (`webgpu` and `webgl`) detects WebGPU at run time, so a
/// browser that defines `navigator.gpu` but has no adapter still gets WebGL2. Natively: every
/// backend compiled in (Vulkan; lavapipe where there is no GPU).
pub async fn instance() -> wgpu::Instance {
    let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
    descriptor.backends = BUILT_BACKENDS;
    if descriptor
        .backends
        .contains(wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL)
    {
        wgpu::util::new_instance_with_webgpu_detection(descriptor).await
    } else {
        wgpu::Instance::new(descriptor)
    }
}

/// The backends of this build, in words for errors.
pub fn built_backends_name() -> &'static str {
    match (
        BUILT_BACKENDS.contains(wgpu::Backends::BROWSER_WEBGPU),
        BUILT_BACKENDS.contains(wgpu::Backends::GL),
    ) {
        _ if !cfg!(target_arch = "wasm32") => "any native backend",
        (true, true) => "WebGPU or WebGL2",
        (true, false) => "WebGPU",
        (false, true) => "WebGL2",
        (false, false) => "no backend",
    }
}

#[cfg(all(
    target_arch = "wasm32",
    not(any(feature = "webgpu", feature = "webgl"))
))]
compile_error!(
    "twolinks-render for the browser needs the `webgpu` or the `webgl` feature (or both)"
);

#[cfg(target_arch = "wasm32")]
const BUILT_BACKENDS: wgpu::Backends = {
    let webgpu = if cfg!(feature = "webgpu") {
        wgpu::Backends::BROWSER_WEBGPU
    } else {
        wgpu::Backends::empty()
    };
    let webgl = if cfg!(feature = "webgl") {
        wgpu::Backends::GL
    } else {
        wgpu::Backends::empty()
    };
    webgpu.union(webgl)
};
#[cfg(not(target_arch = "wasm32"))]
const BUILT_BACKENDS: wgpu::Backends = wgpu::Backends::all();

/// The limits a device on `adapter` asks for: on GL (WebGL2), WebGL2's floor, so the picture
/// is drawn under the same limits in every browser; elsewhere (WebGPU, Vulkan) the best of
/// WebGPU's defaults and wgpu's downlevel defaults that the adapter meets, which bring storage
/// buffers and compute (the map's and the butterfly's kernels), or WebGL2's floor where it meets neither. The texture
/// sizes are always the adapter's own.
pub fn device_limits(adapter: &wgpu::Adapter) -> wgpu::Limits {
    let offered = adapter.limits();
    let webgl2 = wgpu::Limits::downlevel_webgl2_defaults();
    let chosen = if adapter.get_info().backend == wgpu::Backend::Gl {
        webgl2
    } else {
        [wgpu::Limits::defaults(), wgpu::Limits::downlevel_defaults()]
            .into_iter()
            .find(|tier| tier.check_limits(&offered))
            .unwrap_or(webgl2)
    };
    chosen.using_resolution(offered)
}

/// A device on `adapter` with [`device_limits`].
pub async fn request_device(
    adapter: &wgpu::Adapter,
    label: &str,
) -> Result<(wgpu::Device, wgpu::Queue), RenderError> {
    let device = adapter
        .request_device(&wgpu::DeviceDescriptor {
            label: Some(label),
            required_limits: device_limits(adapter),
            ..Default::default()
        })
        .await?;
    Ok(device)
}

/// Invocations per workgroup of every compute kernel here (the pendulums' step, the
/// butterfly's copies).
pub const WORKGROUP_SIZE: u32 = 64;

/// Whether a device with `limits` can run the compute kernels: a storage buffer in the compute
/// stage and workgroups of [`WORKGROUP_SIZE`] (a kernel checks its buffers' sizes itself).
/// False under WebGL2's limits.
pub fn supports_compute(limits: &wgpu::Limits) -> bool {
    limits.max_storage_buffers_per_shader_stage >= 1
        && limits.max_compute_workgroup_size_x >= WORKGROUP_SIZE
        && limits.max_compute_invocations_per_workgroup >= WORKGROUP_SIZE
        && limits.max_compute_workgroups_per_dimension >= 1
}

/// A render pass over `target`, cleared to black first: every picture here starts from black.
pub(crate) fn clearing_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    target: &wgpu::TextureView,
    label: &str,
) -> wgpu::RenderPass<'e> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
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
    })
}

/// A canvas surface with a device that can draw on it: in the browser, WebGPU where the
/// browser offers an adapter and WebGL2 otherwise.
pub struct Surface {
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    backend: wgpu::Backend,
    viewport: Viewport,
    /// Why the device was lost, once it has been.
    lost: DeviceLoss,
}

impl Surface {
    /// Creates the surface on `target` (a canvas in the browser) and a device that can draw on it.
    pub async fn new(
        target: impl Into<wgpu::SurfaceTarget<'static>>,
        viewport: Viewport,
    ) -> Result<Self, RenderError> {
        let instance = instance().await;
        let surface = instance.create_surface(target)?;
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                compatible_surface: Some(&surface),
                ..Default::default()
            })
            .await
            .map_err(|source| RenderError::NoAdapter {
                backends: built_backends_name(),
                source,
            })?;
        let (device, queue) = request_device(&adapter, "twolinks").await?;
        let mut config = surface
            .get_default_config(
                &adapter,
                viewport.width_px.max(1),
                viewport.height_px.max(1),
            )
            .ok_or(RenderError::UnsupportedSurface)?;
        config.alpha_mode = wgpu::CompositeAlphaMode::Opaque;
        surface.configure(&device, &config);
        let lost = DeviceLoss::watch(&device);
        Ok(Self {
            surface,
            device,
            queue,
            config,
            backend: adapter.get_info().backend,
            viewport,
            lost,
        })
    }

    /// Why the device was lost (a driver reset, the browser reclaiming it, [`Self::destroy_device`]),
    /// once it has been: from then on nothing it draws or computes is kept.
    pub fn device_lost(&self) -> Option<String> {
        self.lost.reason()
    }

    /// Destroys the device, as a driver reset would (the test of recovery); the loss is
    /// reported through [`Self::device_lost`] once the backend has processed it.
    pub fn destroy_device(&self) {
        self.device.destroy();
    }

    /// The backend in use.
    pub fn backend(&self) -> wgpu::Backend {
        self.backend
    }

    /// The device, to share with other GPU work.
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    /// The device's queue.
    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    /// The drawing size.
    pub fn viewport(&self) -> Viewport {
        self.viewport
    }

    /// The texture format frames are drawn in.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.config.format
    }

    /// Follows a canvas resize (or rotation, or a new device pixel ratio).
    pub fn resize(&mut self, viewport: Viewport) {
        let max_side = self.device.limits().max_texture_dimension_2d;
        let viewport = Viewport {
            width_px: viewport.width_px.clamp(1, max_side),
            height_px: viewport.height_px.clamp(1, max_side),
            ..viewport
        };
        if viewport == self.viewport {
            return;
        }
        self.viewport = viewport;
        self.config.width = viewport.width_px;
        self.config.height = viewport.height_px;
        self.surface.configure(&self.device, &self.config);
    }

    /// Draws and presents whatever `encode` records into the frame's texture; a frame the
    /// surface cannot take now is skipped.
    pub fn render_with(
        &mut self,
        encode: impl FnOnce(&mut wgpu::CommandEncoder, &wgpu::TextureView),
    ) {
        let Some(texture) = self.next_texture() else {
            return;
        };
        let target = texture
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        encode(&mut encoder, &target);
        self.queue.submit([encoder.finish()]);
        self.queue.present(texture);
    }

    /// The frame's texture, or None (reconfigured) when the surface cannot give one now.
    fn next_texture(&mut self) -> Option<wgpu::SurfaceTexture> {
        match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(texture)
            | wgpu::CurrentSurfaceTexture::Suboptimal(texture) => Some(texture),
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&self.device, &self.config);
                None
            }
            wgpu::CurrentSurfaceTexture::Timeout
            | wgpu::CurrentSurfaceTexture::Occluded
            | wgpu::CurrentSurfaceTexture::Validation => None,
        }
    }
}

/// Why a device was lost, once it has been (a driver reset, the browser reclaiming it,
/// `Device::destroy`), as wgpu's device-lost callback reported it.
#[derive(Clone, Debug, Default)]
pub struct DeviceLoss(Arc<Mutex<Option<String>>>);

impl DeviceLoss {
    /// Starts watching `device` (this replaces any callback set before).
    pub fn watch(device: &wgpu::Device) -> Self {
        let loss = Self::default();
        let reported = Arc::clone(&loss.0);
        device.set_device_lost_callback(move |reason, message| {
            let what = match reason {
                wgpu::DeviceLostReason::Destroyed => "the device was destroyed",
                wgpu::DeviceLostReason::Unknown => "the device was lost",
            };
            let why = if message.is_empty() {
                what.to_owned()
            } else {
                format!("{what} ({message})")
            };
            if let Ok(mut slot) = reported.lock() {
                *slot = Some(why);
            }
        });
        loss
    }

    /// The loss in words; None while the device works.
    pub fn reason(&self) -> Option<String> {
        self.0.lock().ok().and_then(|slot| slot.clone())
    }
}
