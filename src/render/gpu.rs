//! The GPU backend: wgpu, off-screen, rasterizing ID images.
//!
//! One device and one pipeline for the whole process, created on first use. Each world's
//! visual geometry is tessellated into one vertex buffer (world-frame positions and the
//! render part's id) once per world value. A request renders into three `R32Uint` targets
//! (the id, and the bits of the view depth and of the shade) with a depth test; all
//! requests of one call go into one submission, and the targets are read back together.
//! It draws the render scene's shapes, which are boxes or triangle meshes, so both backends
//! see the same triangles.

use std::sync::{Arc, Mutex, OnceLock};

use bytemuck::{Pod, Zeroable};

use super::camera::Camera;
use super::image::IdImage;
use super::scene::RenderScene;
use super::RenderError;

/// One image to render: a camera, and optionally only some render parts.
pub struct GpuRequest<'a> {
    /// The camera.
    pub camera: Camera,
    /// Draw only these parts (`None`: all).
    pub only: Option<&'a [usize]>,
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Vertex {
    position: [f32; 3],
    part: u32,
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Uniforms {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    axis: [f32; 4],
}

/// The shared wgpu device and pipeline.
pub struct GpuRenderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    info: wgpu::AdapterInfo,
    scenes: Mutex<Vec<(usize, Arc<GpuScene>)>>,
}

struct GpuScene {
    // Keeps the render scene alive so its address identifies it.
    _scene: Arc<RenderScene>,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    /// Index range of each render part.
    ranges: Vec<std::ops::Range<u32>>,
}

const SHADER: &str = r#"
struct Uniforms {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    axis: vec4<f32>,
};
@group(0) @binding(0) var<uniform> u: Uniforms;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) @interpolate(flat) part: u32,
};

@vertex
fn vs(@location(0) position: vec3<f32>, @location(1) part: u32) -> VertexOut {
    var out: VertexOut;
    out.clip = u.view_proj * vec4<f32>(position, 1.0);
    out.world = position;
    out.part = part;
    return out;
}

// Depth and shade travel as the bits of f32s in R32Uint targets: GL's downlevel devices
// (llvmpipe) cannot render to R32Float.
struct FragmentOut {
    @location(0) id: u32,
    @location(1) depth: u32,
    @location(2) shade: u32,
};

@fragment
fn fs(in: VertexOut) -> FragmentOut {
    var out: FragmentOut;
    out.id = in.part + 1u;
    let to_eye = in.world - u.eye.xyz;
    out.depth = bitcast<u32>(dot(to_eye, u.axis.xyz));
    let n = normalize(cross(dpdx(in.world), dpdy(in.world)));
    out.shade = bitcast<u32>(abs(dot(n, normalize(to_eye))));
    return out;
}
"#;

static SHARED: OnceLock<Result<GpuRenderer, RenderError>> = OnceLock::new();

impl GpuRenderer {
    /// The process's GPU renderer, made on first use; an error when no adapter exists.
    pub fn shared() -> Result<&'static GpuRenderer, RenderError> {
        SHARED
            .get_or_init(|| {
                crate::panics::catch(GpuRenderer::new).unwrap_or_else(|_| {
                    Err(RenderError::Gpu(
                        "the wgpu driver panicked while starting".into(),
                    ))
                })
            })
            .as_ref()
            .map_err(Clone::clone)
    }

    fn new() -> Result<GpuRenderer, RenderError> {
        let desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        let tried = format!("{:?}", desc.backends);
        let instance = wgpu::Instance::new(desc);
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: None,
            ..Default::default()
        }))
        .map_err(|e| RenderError::NoAdapter {
            tried: format!("{tried}: {e}"),
        })?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("spatula"),
            required_limits: wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| RenderError::Gpu(format!("no device: {e}")))?;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("spatula ids"),
            source: wgpu::ShaderSource::Wgsl(SHADER.into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("uniforms"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("spatula ids"),
            bind_group_layouts: &[Some(&layout)],
            ..Default::default()
        });
        let target = |format| {
            Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })
        };
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("spatula ids"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Uint32],
                })],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                cull_mode: None,
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: wgpu::TextureFormat::Depth32Float,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs"),
                compilation_options: Default::default(),
                targets: &[
                    target(wgpu::TextureFormat::R32Uint),
                    target(wgpu::TextureFormat::R32Uint),
                    target(wgpu::TextureFormat::R32Uint),
                ],
            }),
            multiview_mask: None,
            cache: None,
        });
        Ok(GpuRenderer {
            device,
            queue,
            pipeline,
            layout,
            info: adapter.get_info(),
            scenes: Mutex::new(Vec::new()),
        })
    }

    /// True for a real GPU (not a software rasterizer such as llvmpipe).
    pub fn is_hardware(&self) -> bool {
        self.info.device_type != wgpu::DeviceType::Cpu
    }

    /// The adapter, in words.
    pub fn describe(&self) -> String {
        format!(
            "{} ({:?}, {:?}{})",
            self.info.name,
            self.info.backend,
            self.info.device_type,
            if self.is_hardware() {
                ""
            } else {
                "; software: `auto` uses CPU ray casting instead"
            }
        )
    }

    fn scene(&self, scene: &Arc<RenderScene>) -> Arc<GpuScene> {
        let key = Arc::as_ptr(scene) as usize;
        let mut cache = self.scenes.lock().unwrap_or_else(|p| p.into_inner());
        if let Some((_, s)) = cache.iter().find(|(k, _)| *k == key) {
            return s.clone();
        }
        let built = Arc::new(self.upload(scene));
        // A few worlds at a time: queries move between a handful of candidate worlds.
        if cache.len() >= 8 {
            cache.remove(0);
        }
        cache.push((key, built.clone()));
        built
    }

    fn upload(&self, scene: &Arc<RenderScene>) -> GpuScene {
        use wgpu::util::DeviceExt;
        let mut vertices: Vec<Vertex> = Vec::new();
        let mut indices: Vec<u32> = Vec::new();
        let mut ranges = Vec::with_capacity(scene.parts.len());
        for (p, part) in scene.parts.iter().enumerate() {
            let start = indices.len() as u32;
            for (shape, at) in &part.shapes {
                let (vs, ts) = super::scene::tessellate(shape.0.as_ref());
                let base = vertices.len() as u32;
                vertices.extend(vs.iter().map(|v| {
                    let w = at * *v;
                    Vertex {
                        position: [w.x, w.y, w.z],
                        part: p as u32,
                    }
                }));
                indices.extend(ts.iter().flat_map(|t| t.map(|i| i + base)));
            }
            ranges.push(start..indices.len() as u32);
        }
        if vertices.is_empty() {
            vertices.push(Vertex {
                position: [0.0; 3],
                part: 0,
            });
            indices.extend([0, 0, 0]);
        }
        let vbuf = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("vertices"),
                contents: bytemuck::cast_slice(&vertices),
                usage: wgpu::BufferUsages::VERTEX,
            });
        let ibuf = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("indices"),
                contents: bytemuck::cast_slice(&indices),
                usage: wgpu::BufferUsages::INDEX,
            });
        GpuScene {
            _scene: scene.clone(),
            vertices: vbuf,
            indices: ibuf,
            ranges,
        }
    }

    /// Renders every request in one submission and reads the images back.
    pub fn render(
        &self,
        scene: &Arc<RenderScene>,
        requests: &[GpuRequest<'_>],
    ) -> Result<Vec<IdImage>, RenderError> {
        let gpu_scene = self.scene(scene);
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("ids") });
        let readbacks: Vec<Readback> = requests
            .iter()
            .map(|r| self.encode(&mut encoder, &gpu_scene, r))
            .collect();
        self.queue.submit([encoder.finish()]);
        for rb in &readbacks {
            for b in &rb.buffers {
                b.slice(..).map_async(wgpu::MapMode::Read, |_| {});
            }
        }
        self.device
            .poll(wgpu::PollType::Wait {
                submission_index: None,
                timeout: None,
            })
            .map_err(|e| RenderError::Gpu(format!("waiting for the GPU: {e}")))?;
        readbacks.iter().map(Readback::image).collect()
    }

    /// Records one request into `encoder`: its three targets cleared, the scene (or the
    /// request's parts) drawn with a depth test, the targets copied to buffers to map.
    fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        scene: &GpuScene,
        r: &GpuRequest<'_>,
    ) -> Readback {
        let (w, h) = (r.camera.intrinsics.width, r.camera.intrinsics.height);
        let size = wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        };
        let texture = |format, usage| {
            self.device.create_texture(&wgpu::TextureDescriptor {
                label: None,
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let color = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
        let targets = [0, 1, 2].map(|_| texture(wgpu::TextureFormat::R32Uint, color));
        let depth = texture(
            wgpu::TextureFormat::Depth32Float,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let bind = self.camera_bindings(&r.camera);
        Self::draw(
            encoder,
            &self.pipeline,
            &bind,
            scene,
            r.only,
            &targets,
            &depth,
        );
        self.copy_out(encoder, &targets, size)
    }

    /// The bind group of the camera's uniforms.
    fn camera_bindings(&self, camera: &Camera) -> wgpu::BindGroup {
        use wgpu::util::DeviceExt;
        let uniforms = uniforms_for(camera);
        let ubuf = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("uniforms"),
                contents: bytemuck::bytes_of(&uniforms),
                usage: wgpu::BufferUsages::UNIFORM,
            });
        self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &self.layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: ubuf.as_entire_binding(),
            }],
        })
    }

    /// One render pass: the targets cleared to 0 and the depth to 1, then `only`'s parts
    /// (or every part) drawn.
    fn draw(
        encoder: &mut wgpu::CommandEncoder,
        pipeline: &wgpu::RenderPipeline,
        bind: &wgpu::BindGroup,
        scene: &GpuScene,
        only: Option<&[usize]>,
        targets: &[wgpu::Texture; 3],
        depth: &wgpu::Texture,
    ) {
        let views: Vec<wgpu::TextureView> = targets
            .iter()
            .map(|t| t.create_view(&Default::default()))
            .collect();
        let depth_view = depth.create_view(&Default::default());
        let attachments: Vec<Option<wgpu::RenderPassColorAttachment>> = views
            .iter()
            .map(|v| {
                Some(wgpu::RenderPassColorAttachment {
                    view: v,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })
            })
            .collect();
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("ids"),
            color_attachments: &attachments,
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind, &[]);
        pass.set_vertex_buffer(0, scene.vertices.slice(..));
        pass.set_index_buffer(scene.indices.slice(..), wgpu::IndexFormat::Uint32);
        match only {
            Some(parts) => {
                for &p in parts {
                    let range = scene.ranges[p].clone();
                    if !range.is_empty() {
                        pass.draw_indexed(range, 0, 0..1);
                    }
                }
            }
            None => {
                let end = scene.ranges.last().map_or(0, |r| r.end);
                if end > 0 {
                    pass.draw_indexed(0..end, 0, 0..1);
                }
            }
        }
    }

    /// Copies the three targets into buffers that can be mapped, rows padded to 256 bytes.
    fn copy_out(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        targets: &[wgpu::Texture; 3],
        size: wgpu::Extent3d,
    ) -> Readback {
        let (w, h) = (size.width, size.height);
        let padded = (w * 4).div_ceil(256) * 256;
        let buffers = [0, 1, 2].map(|_| {
            self.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("readback"),
                size: (padded * h) as u64,
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            })
        });
        for (t, b) in targets.iter().zip(&buffers) {
            encoder.copy_texture_to_buffer(
                wgpu::TexelCopyTextureInfo {
                    texture: t,
                    mip_level: 0,
                    origin: wgpu::Origin3d::ZERO,
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::TexelCopyBufferInfo {
                    buffer: b,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(padded),
                        rows_per_image: Some(h),
                    },
                },
                size,
            );
        }
        Readback {
            buffers,
            width: w,
            height: h,
            padded,
        }
    }
}

/// The buffers one request's targets are copied into: id, depth bits, shade bits.
struct Readback {
    buffers: [wgpu::Buffer; 3],
    width: u32,
    height: u32,
    /// Bytes per row, padded to 256.
    padded: u32,
}

impl Readback {
    /// The mapped buffers as an ID image (depth infinite and shade 0 where nothing was
    /// drawn); unmaps them.
    fn image(&self) -> Result<IdImage, RenderError> {
        let mut img = IdImage::empty(self.width, self.height);
        self.rows(&self.buffers[0], &mut |i, b| {
            img.ids[i] = u32::from_le_bytes(b)
        })?;
        self.rows(&self.buffers[1], &mut |i, b| {
            img.depth[i] = f32::from_le_bytes(b)
        })?;
        self.rows(&self.buffers[2], &mut |i, b| {
            img.shade[i] = f32::from_le_bytes(b)
        })?;
        for i in 0..img.ids.len() {
            if img.ids[i] == 0 {
                img.depth[i] = f32::INFINITY;
                img.shade[i] = 0.0;
            }
        }
        for b in &self.buffers {
            b.unmap();
        }
        Ok(img)
    }

    /// Hands each pixel's four bytes of mapped buffer `b` to `out`, by pixel index.
    fn rows(
        &self,
        b: &wgpu::Buffer,
        out: &mut dyn FnMut(usize, [u8; 4]),
    ) -> Result<(), RenderError> {
        let data = b
            .slice(..)
            .get_mapped_range()
            .map_err(|e| RenderError::Gpu(format!("reading the image back: {e:?}")))?;
        let (w, h) = (self.width as usize, self.height as usize);
        for v in 0..h {
            let row = &data[v * self.padded as usize..][..w * 4];
            for (u, px) in row.chunks_exact(4).enumerate() {
                out(v * w + u, [px[0], px[1], px[2], px[3]]);
            }
        }
        Ok(())
    }
}

/// World-to-clip for the optical frame (x right, y down, z forward), wgpu's depth in 0..1.
fn uniforms_for(camera: &Camera) -> Uniforms {
    let i = &camera.intrinsics;
    let f = i.focal();
    let (w, h) = (i.width as f64, i.height as f64);
    let (n, fa) = (i.near, i.far);
    let proj = nalgebra::Matrix4::new(
        2.0 * f / w,
        0.0,
        0.0,
        0.0,
        0.0,
        -2.0 * f / h,
        0.0,
        0.0,
        0.0,
        0.0,
        fa / (fa - n),
        -fa * n / (fa - n),
        0.0,
        0.0,
        1.0,
        0.0,
    );
    let view = camera.pose.isometry().inverse().to_homogeneous();
    let m = proj * view;
    let mut view_proj = [[0f32; 4]; 4];
    for c in 0..4 {
        for r in 0..4 {
            view_proj[c][r] = m[(r, c)] as f32;
        }
    }
    let o = camera.origin();
    let axis = camera.pose.isometry().rotation * nalgebra::Vector3::z();
    Uniforms {
        view_proj,
        eye: [o[0] as f32, o[1] as f32, o[2] as f32, 1.0],
        axis: [axis.x as f32, axis.y as f32, axis.z as f32, 0.0],
    }
}
