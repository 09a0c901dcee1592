//! A buffer being copied back from the GPU: how pictures and pendulums both come back. The map
//! is asked for once the copy is submitted; the browser's event loop drives it, natively the
//! device is polled.

use futures_channel::oneshot;

type MapResult = Result<(), wgpu::BufferAsyncError>;

/// A readback buffer whose map for reading has been asked for.
pub(crate) struct Readback {
    /// Polled while waiting natively; the browser drives the map itself.
    #[cfg(not(target_arch = "wasm32"))]
    device: wgpu::Device,
    buffer: wgpu::Buffer,
    mapped: oneshot::Receiver<MapResult>,
}

impl Readback {
    /// Maps `buffer` for reading; call after the copy into it was submitted.
    pub(crate) fn start(device: &wgpu::Device, buffer: wgpu::Buffer) -> Self {
        #[cfg(target_arch = "wasm32")]
        let _ = device;
        let (sender, mapped) = oneshot::channel();
        buffer
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |result| {
                // A dropped receiver means nobody wants the copy any more.
                let _ = sender.send(result);
            });
        Self {
            #[cfg(not(target_arch = "wasm32"))]
            device: device.clone(),
            buffer,
            mapped,
        }
    }

    /// Copies `size` bytes of `source` from `offset` into a new buffer and asks for its map.
    pub(crate) fn copy_of(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        (source, offset, size): (&wgpu::Buffer, u64, u64),
        label: &str,
    ) -> Self {
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder =
            device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some(label) });
        encoder.copy_buffer_to_buffer(source, offset, &readback, 0, size);
        queue.submit([encoder.finish()]);
        Self::start(device, readback)
    }

    /// The mapped buffer, once the map resolves on its own (the browser); the reason in words
    /// if it failed.
    pub(crate) async fn mapped(self) -> Result<wgpu::Buffer, String> {
        match self.mapped.await {
            Ok(result) => result.map_err(|e| e.to_string())?,
            Err(oneshot::Canceled) => return Err("the copy was dropped by the GPU".into()),
        }
        Ok(self.buffer)
    }

    /// Blocks until the buffer is mapped (native only: the browser cannot block).
    #[cfg(not(target_arch = "wasm32"))]
    pub(crate) fn wait(mut self) -> Result<wgpu::Buffer, String> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| e.to_string())?;
        match self.mapped.try_recv() {
            Ok(Some(result)) => result.map_err(|e| e.to_string())?,
            Ok(None) | Err(oneshot::Canceled) => {
                return Err("the GPU finished without mapping the copy".into());
            }
        }
        Ok(self.buffer)
    }
}

/// A mapped buffer's contents as `T`s, then unmapped. Copied, not cast in place: the mapping's
/// alignment is not promised to suit them.
pub(crate) fn read_pods<T: bytemuck::Pod>(buffer: &wgpu::Buffer) -> Result<Vec<T>, String> {
    let mapped = buffer
        .slice(..)
        .get_mapped_range()
        .map_err(|e| e.to_string())?;
    let values = bytemuck::pod_collect_to_vec(&mapped);
    drop(mapped);
    buffer.unmap();
    Ok(values)
}
