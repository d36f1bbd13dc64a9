//! Recordings read back with rerun's own decoder, for tests and scripts.

use std::path::Path;

use rerun::external::re_sdk_types::blueprint::archetypes as bp;
use rerun::{LineStrips3D, Points3D, Scalars, SeriesLines, Transform3D};

use crate::error::IoError;
use crate::observer::rerun::session::UPDATE_TIMELINE;
use crate::observer::sink::StreamError;

/// A recording read back: its data (the recording store) and its layout
/// (the blueprint store), decoded into chunks.
#[derive(Debug, Default)]
pub struct Readback {
    chunks: Vec<rerun::log::Chunk>,
    blueprint: Vec<rerun::log::Chunk>,
}

/// The timeline called `name` (an invalid name matches no data).
fn timeline(name: &str) -> rerun::TimelineName {
    rerun::TimelineName::try_new(name).unwrap_or_else(|_| rerun::TimelineName::from_static_str("?"))
}

fn same_entity(chunk: &rerun::log::Chunk, entity: &str) -> bool {
    chunk.entity_path().to_string().trim_start_matches('/') == entity.trim_start_matches('/')
}

/// Every string of `component` that `chunks` hold for `entity`, in order.
fn strings(chunks: &[rerun::log::Chunk], entity: &str, component: rerun::ComponentIdentifier) -> Vec<String> {
    chunks
        .iter()
        .filter(|c| same_entity(c, entity))
        .flat_map(|c| {
            c.iter_slices::<String>(component)
                .flatten()
                .map(|s| s.to_string())
                .collect::<Vec<_>>()
        })
        .collect()
}

impl Readback {
    /// Decodes the messages of a memory sink or a file.
    pub fn from_messages(messages: &[rerun::log::LogMsg]) -> Result<Self, StreamError> {
        let mut out = Self::default();
        for message in messages {
            if let rerun::log::LogMsg::ArrowMsg(store, arrow) = message {
                let chunk = rerun::log::Chunk::from_arrow_msg(arrow)
                    .map_err(|e| StreamError::Deliver(e.to_string()))?;
                match store.kind() {
                    rerun::StoreKind::Recording => out.chunks.push(chunk),
                    rerun::StoreKind::Blueprint => out.blueprint.push(chunk),
                }
            }
        }
        Ok(out)
    }

    /// Reads an `.rrd` file with rerun's decoder.
    pub fn from_file(path: &Path) -> Result<Self, StreamError> {
        let bad = |e: &dyn std::fmt::Display| StreamError::Open {
            sink: format!("read {}", path.display()),
            message: e.to_string(),
        };
        let file = std::fs::File::open(path).map_err(|e| IoError::new("read", path, e))?;
        let decoder =
            re_log_encoding::DecoderApp::decode_eager(std::io::BufReader::new(file)).map_err(|e| bad(&e))?;
        let messages = decoder.collect::<Result<Vec<_>, _>>().map_err(|e| bad(&e))?;
        Self::from_messages(&messages)
    }

    /// Every entity path that holds data, sorted (without rerun's own
    /// bookkeeping entities such as `/__properties`).
    pub fn entity_paths(&self) -> Vec<String> {
        let mut paths: Vec<String> = self
            .chunks
            .iter()
            .map(|c| c.entity_path().to_string())
            .filter(|p| !p.starts_with("/__"))
            .collect();
        paths.sort();
        paths.dedup();
        paths
    }

    /// The scalars logged at `entity` (written without the leading `/`),
    /// as `(update, value)` sorted by update.
    pub fn scalars(&self, entity: &str) -> Vec<(i64, f64)> {
        self.scalars_on(entity, UPDATE_TIMELINE)
    }

    /// The scalars logged at `entity` as `(time, value)` on `timeline`
    /// (durations in nanoseconds), sorted by time.
    pub fn scalars_on(&self, entity: &str, on: &str) -> Vec<(i64, f64)> {
        let component = Scalars::descriptor_scalars().component;
        let mut out = Vec::new();
        for chunk in self.chunks.iter().filter(|c| same_entity(c, entity)) {
            let times = chunk.iter_component_indices(timeline(on), component);
            for ((time, _), values) in times.zip(chunk.iter_slices::<f64>(component)) {
                out.extend(values.iter().map(|&v| (time.as_i64(), v)));
            }
        }
        out.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
        out
    }

    /// The times (sorted) at which `entity` got a row of data on `timeline`
    /// (sequence numbers, or nanoseconds on a duration timeline).
    pub fn times(&self, entity: &str, on: &str) -> Vec<i64> {
        let tl = timeline(on);
        let mut out: Vec<i64> = self
            .chunks
            .iter()
            .filter(|c| same_entity(c, entity) && !c.is_static())
            .flat_map(|c| c.iter_indices(&tl).map(|(t, _)| t.as_i64()).collect::<Vec<_>>())
            .collect();
        out.sort_unstable();
        out
    }

    /// The updates at which `entity` got a row of data (on the `update` timeline).
    pub fn updates(&self, entity: &str) -> Vec<i64> {
        self.times(entity, UPDATE_TIMELINE)
    }

    /// Whether `entity` has static data (styles, shapes).
    pub fn has_static(&self, entity: &str) -> bool {
        self.chunks
            .iter()
            .any(|c| same_entity(c, entity) && c.is_static())
    }

    /// What the viewer shows of `component` of `entity` at `time` on
    /// `timeline`: the values of the latest row at or before `time` (the
    /// last logged among equal times), or static data.
    fn latest<T>(
        &self,
        entity: &str,
        component: rerun::ComponentIdentifier,
        on: &str,
        time: i64,
        values: impl Fn(&rerun::log::Chunk) -> Vec<T>,
    ) -> Vec<T> {
        let mut best: Option<((i64, rerun::log::RowId), T)> = None;
        for chunk in self.chunks.iter().filter(|c| same_entity(c, entity)) {
            let indices: Vec<(i64, rerun::log::RowId)> = chunk
                .iter_component_indices(timeline(on), component)
                .map(|(t, r)| (if chunk.is_static() { i64::MIN } else { t.as_i64() }, r))
                .collect();
            for (index, value) in indices.into_iter().zip(values(chunk)) {
                if index.0 <= time && best.as_ref().is_none_or(|(b, _)| index > *b) {
                    best = Some((index, value));
                }
            }
        }
        best.map(|(_, v)| vec![v]).unwrap_or_default()
    }

    /// The line strips (3-D points) of `entity` the viewer shows at `time` on `timeline`.
    pub fn strips_at_time(&self, entity: &str, on: &str, time: i64) -> Vec<Vec<[f32; 3]>> {
        let component = LineStrips3D::descriptor_strips().component;
        self.latest(entity, component, on, time, |c| {
            c.iter_slices::<&[[f32; 3]]>(component)
                .map(|strips| strips.iter().map(|s| s.to_vec()).collect::<Vec<_>>())
                .collect()
        })
        .into_iter()
        .flatten()
        .collect()
    }

    /// The 3-D points of `entity` the viewer shows at `time` on `timeline`.
    pub fn points_at_time(&self, entity: &str, on: &str, time: i64) -> Vec<[f32; 3]> {
        let component = Points3D::descriptor_positions().component;
        self.latest(entity, component, on, time, |c| {
            c.iter_slices::<[f32; 3]>(component).map(|p| p.to_vec()).collect()
        })
        .into_iter()
        .flatten()
        .collect()
    }

    /// The translation of `entity`'s transform the viewer uses at `time` on `timeline`.
    pub fn translation_at_time(&self, entity: &str, on: &str, time: i64) -> Option<[f32; 3]> {
        let component = Transform3D::descriptor_translation().component;
        self.latest(entity, component, on, time, |c| {
            c.iter_slices::<[f32; 3]>(component)
                .map(|p| p.first().copied())
                .collect()
        })
        .into_iter()
        .flatten()
        .next()
    }

    /// The line strips logged at `entity` at `update` (on the update timeline).
    pub fn strips_at(&self, entity: &str, update: i64) -> Vec<Vec<[f32; 3]>> {
        let component = LineStrips3D::descriptor_strips().component;
        let tl = timeline(UPDATE_TIMELINE);
        let mut out = Vec::new();
        for chunk in self.chunks.iter().filter(|c| same_entity(c, entity)) {
            let times = chunk.iter_component_indices(tl, component);
            for ((time, _), strips) in times.zip(chunk.iter_slices::<&[[f32; 3]]>(component)) {
                if time.as_i64() == update {
                    out.extend(strips.iter().map(|s| s.to_vec()));
                }
            }
        }
        out
    }

    /// The series names of `entity` (its static style).
    pub fn series_names(&self, entity: &str) -> Vec<String> {
        strings(&self.chunks, entity, SeriesLines::descriptor_names().component)
    }

    /// The components `entity` has data for (e.g. `Boxes3D:half_sizes`), sorted.
    pub fn components(&self, entity: &str) -> Vec<String> {
        let mut out: Vec<String> = self
            .chunks
            .iter()
            .filter(|c| same_entity(c, entity))
            .flat_map(|c| {
                c.component_descriptors()
                    .map(|d| d.component.to_string())
                    .collect::<Vec<_>>()
            })
            .collect();
        out.sort();
        out.dedup();
        out
    }

    /// Every colour logged at `entity`, as `[r, g, b, a]`.
    pub fn colours_of(&self, entity: &str) -> Vec<[u8; 4]> {
        self.colours()
            .into_iter()
            .filter(|(e, _)| e.trim_start_matches('/') == entity.trim_start_matches('/'))
            .map(|(_, c)| c)
            .collect()
    }

    /// Every colour logged, as `(entity, [r, g, b, a])`.
    pub fn colours(&self) -> Vec<(String, [u8; 4])> {
        let mut out = Vec::new();
        for chunk in &self.chunks {
            let components: Vec<rerun::ComponentIdentifier> = chunk
                .component_descriptors()
                .filter(|d| {
                    d.component_type
                        .as_ref()
                        .is_some_and(|t| t.as_str() == "rerun.components.Color")
                })
                .map(|d| d.component)
                .collect();
            for component in components {
                for colours in chunk.iter_slices::<u32>(component) {
                    for &c in colours.iter() {
                        out.push((chunk.entity_path().to_string(), c.to_be_bytes()));
                    }
                }
            }
        }
        out
    }

    /// Every blueprint entity path, sorted.
    pub fn blueprint_paths(&self) -> Vec<String> {
        let mut paths: Vec<String> = self
            .blueprint
            .iter()
            .map(|c| c.entity_path().to_string())
            .collect();
        paths.sort();
        paths.dedup();
        paths
    }

    fn blueprint_strings(&self, entity: &str, component: rerun::ComponentIdentifier) -> Vec<String> {
        strings(&self.blueprint, entity, component)
    }

    /// The views of the layout: `(name, blueprint path, class)`.
    pub fn views(&self) -> Vec<(String, String, String)> {
        let name = bp::ViewBlueprint::descriptor_display_name().component;
        let class = bp::ViewBlueprint::descriptor_class_identifier().component;
        let mut out: Vec<(String, String, String)> = self
            .blueprint_paths()
            .into_iter()
            .filter(|p| p.starts_with("/view/") && p.matches('/').count() == 2)
            .map(|p| {
                let n = self.blueprint_strings(&p, name).pop().unwrap_or_default();
                let c = self.blueprint_strings(&p, class).pop().unwrap_or_default();
                (n, p, c)
            })
            .collect();
        out.sort();
        out
    }

    /// The names of the layout's containers (tab titles among them).
    pub fn container_names(&self) -> Vec<String> {
        let name = bp::ContainerBlueprint::descriptor_display_name().component;
        let mut out: Vec<String> = self
            .blueprint_paths()
            .into_iter()
            .filter(|p| p.starts_with("/container/"))
            .flat_map(|p| self.blueprint_strings(&p, name))
            .collect();
        out.sort();
        out
    }

    /// The 3-vector `component` of blueprint entity `entity` (e.g. an eye's position).
    pub fn blueprint_vector(&self, entity: &str, component: rerun::ComponentIdentifier) -> Option<[f32; 3]> {
        self.blueprint
            .iter()
            .filter(|c| same_entity(c, entity))
            .flat_map(|c| {
                c.iter_slices::<[f32; 3]>(component)
                    .flat_map(|v| v.to_vec())
                    .collect::<Vec<_>>()
            })
            .last()
    }

    /// The `f64` pairs of `component` of blueprint entity `entity` (e.g. a plot's y range).
    pub fn blueprint_range(&self, entity: &str, component: rerun::ComponentIdentifier) -> Option<[f64; 2]> {
        self.blueprint
            .iter()
            .filter(|c| same_entity(c, entity))
            .flat_map(|c| {
                c.iter_slices::<[f64; 2]>(component)
                    .flat_map(|v| v.to_vec())
                    .collect::<Vec<_>>()
            })
            .last()
    }

    /// The timeline the layout opens on.
    pub fn opening_timeline(&self) -> Option<String> {
        let component = bp::TimePanelBlueprint::descriptor_timeline().component;
        self.blueprint_strings("time_panel", component).pop()
    }
}
