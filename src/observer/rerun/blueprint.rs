//! The viewer's layout: a blueprint written here, because rerun 0.36's Rust
//! blueprint API cannot set a view's properties (a 3-D view's eye, a plot's
//! axis range or legend). It logs the same archetypes the Python SDK does
//! (`ContainerBlueprint`, `ViewBlueprint`, `ViewContents`, the properties
//! under `view/ID/PROPERTY`, `ViewportBlueprint`, the panels) into a
//! blueprint store and sends it with the recording.
//!
//! Ids are derived from a key (FNV-1a), so the same layout gives the same
//! blueprint: tests can read it back and find a view by its name.

use rerun::external::re_log_types::{ApplicationId, BlueprintActivationCommand, LogMsg, RecordingId};
use rerun::external::re_sdk_types::blueprint::archetypes as bp;
use rerun::external::re_sdk_types::blueprint::components as bpc;
use rerun::{AsComponents, RecordingStream, RecordingStreamBuilder, SerializedComponentBatch};

use crate::observer::sink::StreamError;
use crate::study::fnv1a;

/// A blueprint id (a UUID) derived from `key`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Id([u8; 16]);

impl Id {
    fn of(key: &str) -> Id {
        let a = fnv1a(format!("{key}#a").as_bytes()).to_be_bytes();
        let b = fnv1a(format!("{key}#b").as_bytes()).to_be_bytes();
        let mut bytes = [0u8; 16];
        bytes[..8].copy_from_slice(&a);
        bytes[8..].copy_from_slice(&b);
        bytes[6] = (bytes[6] & 0x0f) | 0x40; // version 4
        bytes[8] = (bytes[8] & 0x3f) | 0x80; // RFC 4122 variant
        Id(bytes)
    }
}

impl std::fmt::Display for Id {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, b) in self.0.iter().enumerate() {
            if matches!(i, 4 | 6 | 8 | 10) {
                write!(f, "-")?;
            }
            write!(f, "{b:02x}")?;
        }
        Ok(())
    }
}

/// A view of the layout: its class (`3D`, `TimeSeries`), name, origin, the
/// entities it shows, and its properties.
#[derive(Debug, Clone)]
pub struct View {
    id: Id,
    class: &'static str,
    name: String,
    origin: String,
    contents: Vec<String>,
    properties: Vec<(&'static str, Vec<SerializedComponentBatch>)>,
}

impl View {
    fn new(class: &'static str, name: &str, origin: &str, contents: Vec<String>) -> View {
        View {
            id: Id::of(&format!("view {class} {name} {origin} {contents:?}")),
            class,
            name: name.to_string(),
            origin: format!("/{}", origin.trim_start_matches('/')),
            contents,
            properties: Vec::new(),
        }
    }

    /// A 3-D view of the entities under `origin`.
    pub fn spatial3d(name: &str, origin: &str) -> View {
        View::new("3D", name, origin, vec!["$origin/**".into()])
    }

    /// A time-series view of `contents` (entity path queries, `+ path/**`
    /// style, relative paths from the recording's root).
    pub fn time_series(name: &str, contents: impl IntoIterator<Item = String>) -> View {
        let contents: Vec<String> = contents
            .into_iter()
            .map(|c| format!("/{}", c.trim_start_matches('/')))
            .collect();
        View::new("TimeSeries", name, "/", contents)
    }

    /// Sets property `name` (the archetype's name, e.g. `ScalarAxis`).
    pub fn with_property(mut self, name: &'static str, archetype: &dyn AsComponents) -> View {
        self.properties.push((name, archetype.as_serialized_batches()));
        self
    }

    /// The view's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The blueprint entity of the view, `view/UUID`.
    pub fn path(&self) -> String {
        format!("view/{}", self.id)
    }

    fn log(&self, rec: &RecordingStream) -> rerun::RecordingStreamResult<()> {
        let contents = bp::ViewContents::new(
            self.contents
                .iter()
                .map(|q| bpc::QueryExpression(q.as_str().into())),
        );
        rec.log(format!("{}/ViewContents", self.path()), &contents)?;
        let view = bp::ViewBlueprint::new(bpc::ViewClass(self.class.into()))
            .with_display_name(self.name.as_str())
            .with_space_origin(self.origin.as_str());
        rec.log(self.path(), &view)?;
        for (name, batches) in &self.properties {
            rec.log_serialized_batches(format!("{}/{name}", self.path()), false, batches.iter().cloned())?;
        }
        Ok(())
    }
}

/// A part of a layout: a view or a container of parts.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum Part {
    /// One view.
    View(View),
    /// Parts side by side, one above the other, in a grid, or as tabs.
    Container {
        /// Its id.
        #[doc(hidden)]
        id: [u8; 16],
        /// `Horizontal`, `Vertical`, `Grid` or `Tabs`.
        kind: bpc::ContainerKind,
        /// The name shown (on a tab: the tab's title).
        name: String,
        /// The parts.
        parts: Vec<Part>,
        /// Relative sizes of the parts (columns of a horizontal container,
        /// rows of a vertical one); empty: equal.
        shares: Vec<f32>,
    },
}

impl From<View> for Part {
    fn from(v: View) -> Part {
        Part::View(v)
    }
}

impl Part {
    fn container(kind: bpc::ContainerKind, name: &str, parts: Vec<Part>, shares: Vec<f32>) -> Part {
        let key: Vec<String> = parts.iter().map(Part::path).collect();
        Part::Container {
            id: Id::of(&format!("container {kind:?} {name} {key:?}")).0,
            kind,
            name: name.to_string(),
            parts,
            shares,
        }
    }

    /// Parts side by side, with relative widths `shares` (empty: equal).
    pub fn horizontal(name: &str, parts: Vec<Part>, shares: Vec<f32>) -> Part {
        Part::container(bpc::ContainerKind::Horizontal, name, parts, shares)
    }

    /// Parts one above the other, with relative heights `shares` (empty: equal).
    pub fn vertical(name: &str, parts: Vec<Part>, shares: Vec<f32>) -> Part {
        Part::container(bpc::ContainerKind::Vertical, name, parts, shares)
    }

    /// Parts in a grid.
    pub fn grid(name: &str, parts: Vec<Part>) -> Part {
        Part::container(bpc::ContainerKind::Grid, name, parts, Vec::new())
    }

    /// Parts as tabs (each part's name is its tab's title).
    pub fn tabs(name: &str, parts: Vec<Part>) -> Part {
        Part::container(bpc::ContainerKind::Tabs, name, parts, Vec::new())
    }

    /// The blueprint entity: `view/UUID` or `container/UUID`.
    pub fn path(&self) -> String {
        match self {
            Part::View(v) => v.path(),
            Part::Container { id, .. } => format!("container/{}", Id(*id)),
        }
    }

    /// The part's name (a tab's title).
    pub fn name(&self) -> &str {
        match self {
            Part::View(v) => v.name(),
            Part::Container { name, .. } => name,
        }
    }

    /// Every view in the part, depth first.
    pub fn views(&self) -> Vec<&View> {
        match self {
            Part::View(v) => vec![v],
            Part::Container { parts, .. } => parts.iter().flat_map(Part::views).collect(),
        }
    }

    fn log(&self, rec: &RecordingStream) -> rerun::RecordingStreamResult<()> {
        match self {
            Part::View(v) => v.log(rec),
            Part::Container {
                kind,
                name,
                parts,
                shares,
                ..
            } => {
                for p in parts {
                    p.log(rec)?;
                }
                let mut c = bp::ContainerBlueprint::new(*kind)
                    .with_display_name(name.as_str())
                    .with_contents(
                        parts
                            .iter()
                            .map(|p| bpc::IncludedContent(p.path().as_str().into())),
                    );
                let shares: Vec<rerun::datatypes::Float32> =
                    shares.iter().map(|&s| rerun::datatypes::Float32(s)).collect();
                c = match kind {
                    bpc::ContainerKind::Horizontal if !shares.is_empty() => {
                        c.with_col_shares(shares.into_iter().map(bpc::ColumnShare))
                    }
                    bpc::ContainerKind::Vertical if !shares.is_empty() => {
                        c.with_row_shares(shares.into_iter().map(bpc::RowShare))
                    }
                    _ => c,
                };
                if let bpc::ContainerKind::Tabs = kind
                    && let Some(first) = parts.first()
                {
                    c = c.with_active_tab(bpc::ActiveTab(first.path().as_str().into()));
                }
                rec.log(self.path(), &c)
            }
        }
    }
}

/// A whole layout: the root part and the timeline the viewer opens on.
#[derive(Debug, Clone)]
pub struct Layout {
    root: Part,
    timeline: String,
}

impl Layout {
    /// A layout whose root is `root` (a container; a single view is put in
    /// tabs of one), opening on `timeline`.
    pub fn new(root: Part, timeline: &str) -> Layout {
        let root = match root {
            Part::View(v) => Part::tabs(&v.name.clone(), vec![Part::View(v)]),
            container => container,
        };
        Layout {
            root,
            timeline: timeline.to_string(),
        }
    }

    /// The root part.
    pub fn root(&self) -> &Part {
        &self.root
    }

    /// The blueprint's messages (one blueprint store) for recordings of
    /// application `application`.
    fn messages(&self, application: ApplicationId) -> rerun::RecordingStreamResult<Vec<LogMsg>> {
        let (rec, storage) = RecordingStreamBuilder::new(application)
            .recording_id(RecordingId::random())
            .blueprint()
            .memory()?;
        rec.set_time_sequence("blueprint", 0);
        self.root.log(&rec)?;
        let Part::Container { id, .. } = &self.root else {
            unreachable!("Layout::new puts a view into tabs");
        };
        let viewport = bp::ViewportBlueprint::new()
            .with_root_container(bpc::RootContainer(rerun::datatypes::Uuid { bytes: *id }))
            .with_auto_layout(false)
            .with_auto_views(false);
        rec.log("viewport", &viewport)?;
        rec.log(
            "time_panel",
            &bp::TimePanelBlueprint::new()
                .with_timeline(bpc::TimelineName(self.timeline.as_str().into()))
                .with_state(bpc::PanelState::Expanded),
        )?;
        // Follow the newest data: a file opens at its end (the learned
        // movement), a live stream shows each update as it comes.
        rec.log_static(
            "time_panel",
            &bp::TimePanelBlueprint::update_fields().with_play_state(bpc::PlayState::Following),
        )?;
        // The views get the window: the blueprint and selection panels start
        // collapsed (a click opens them).
        for panel in ["blueprint_panel", "selection_panel"] {
            rec.log(
                panel,
                &bp::PanelBlueprint::new().with_state(bpc::PanelState::Collapsed),
            )?;
        }
        // `take` flushes the in-memory stream first.
        Ok(storage.take())
    }

    /// Sends the layout to `rec`, as the one the viewer shows and uses by default.
    pub fn send(&self, rec: &RecordingStream) -> Result<(), StreamError> {
        let deliver =
            |e: &dyn std::fmt::Display| StreamError::Deliver(format!("cannot send the layout: {e}"));
        let application = rec
            .store_info()
            .map(|info| info.application_id().clone())
            .unwrap_or_else(|| ApplicationId::from("pdff"));
        let messages = self.messages(application).map_err(|e| deliver(&e))?;
        let blueprint_id = messages
            .iter()
            .find_map(|m| match m {
                LogMsg::SetStoreInfo(info) => Some(info.info.store_id.clone()),
                _ => None,
            })
            .ok_or_else(|| deliver(&"the blueprint has no store"))?;
        rec.send_blueprint(
            messages,
            BlueprintActivationCommand {
                blueprint_id,
                make_active: true,
                make_default: true,
            },
        );
        Ok(())
    }
}
