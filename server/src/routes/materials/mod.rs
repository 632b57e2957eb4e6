//! `/v1/materials`: show (`get`), download (`blob`), import (`post`), maps and renders on
//! request (`maps`), and edits: queue one (`edits`), list the results (`children`).

pub mod blob;
pub mod children;
pub mod edits;
pub mod export;
pub mod get;
pub mod history;
pub mod maps;
pub mod post;

use std::collections::BTreeMap;

use chrono::{DateTime, Utc};
use serde::Serialize;
use swatch_core::maps::Target;
use swatch_core::package::PackageFormat;
use swatch_core::{Material, blob as blob_format, patterns};
use swatch_store::{MaterialId, MaterialRecord, Store, StoreError, TenantId};

use crate::domain::PatternView;
use crate::problem::Problem;
use crate::signing::{Expiring, Signer};

/// The metadata key of the loss history, served at `/v1/materials/{id}/history` rather than
/// inline.
pub const HISTORY_KEY: &str = "history";
/// The metadata key of an edited material's edit (parent, pattern edits, guides, iterations,
/// losses), as workers record it; shown as the material's `edit`.
pub const EDIT_KEY: &str = "edit";

/// The URL of a material.
pub fn material_url(id: MaterialId) -> String {
    format!("/v1/materials/{id}")
}

/// The prior's shape, as shown.
#[derive(Debug, Clone, Serialize)]
pub struct ArchitectureView {
    /// Input maps N.
    pub inputs: u16,
    /// Internal channels.
    pub channels: u16,
    /// Depth-wise kernel size.
    pub kernel: u16,
}

/// The photo's detail law above R0, as shown: what maps rendered above the optimised
/// resolution continue to (see [`swatch_core::maps::DetailLaw`]).
#[derive(Debug, Clone, Serialize)]
pub struct DetailView {
    /// Radius where the first band starts, in cycles across the tile (R0's Nyquist).
    pub at: u16,
    /// Power per Fourier coefficient relative to the passband's variance, one per
    /// half-octave band from `at` up, each in (0, 1].
    pub levels: Vec<f32>,
}

impl DetailView {
    /// The view of `law`.
    fn of(law: &swatch_core::maps::DetailLaw) -> Self {
        Self {
            at: law.at,
            levels: law.levels.clone(),
        }
    }
}

/// Links of a material.
#[derive(Debug, Clone, Serialize)]
pub struct Links {
    /// The material itself.
    #[serde(rename = "self")]
    pub this: String,
    /// Its blob.
    pub blob: String,
    /// Its flash render.
    pub render: String,
    /// Its loss history.
    pub history: String,
    /// The materials edited from it.
    pub children: String,
    /// Where edits of it are submitted (`POST`; not among the signed links, which only read).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub edits: Option<String>,
    /// The material it was edited from, if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parent: Option<String>,
    /// Its maps by name.
    pub maps: BTreeMap<&'static str, String>,
    /// Its exports by format.
    pub exports: BTreeMap<&'static str, String>,
    /// The capture that made it, if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub capture: Option<String>,
}

impl Links {
    /// The links of material `id`.
    fn of(id: MaterialId, capture: Option<String>, parent: Option<MaterialId>) -> Self {
        let url = material_url(id);
        Self {
            blob: format!("{url}/blob"),
            render: format!("{url}/render"),
            history: format!("{url}/history"),
            children: format!("{url}/children"),
            edits: Some(format!("{url}/edits")),
            parent: parent.map(material_url),
            maps: Target::ALL
                .iter()
                .filter(|t| matches!(t, Target::Map(_)))
                .map(|t| (t.name(), format!("{url}/maps/{}", t.name())))
                .collect(),
            exports: PackageFormat::ALL
                .iter()
                .map(|f| (f.name(), format!("{url}/export?format={}", f.name())))
                .collect(),
            capture,
            this: url,
        }
    }

    /// The same links signed for `tenant` until `expires` (the capture's left out: captures
    /// have their own signed links).
    fn signed(&self, signer: &Signer, tenant: TenantId, expires: DateTime<Utc>) -> Self {
        let sign = |link: &str| {
            // The signature covers the path; a link's own query (`?format=glb`) follows it.
            match link.split_once('?') {
                Some((path, query)) => format!("{}&{query}", signer.sign(path, tenant, expires)),
                None => signer.sign(link, tenant, expires),
            }
        };
        let all =
            |m: &BTreeMap<&'static str, String>| m.iter().map(|(&k, v)| (k, sign(v))).collect();
        Self {
            this: sign(&self.this),
            blob: sign(&self.blob),
            render: sign(&self.render),
            history: sign(&self.history),
            children: sign(&self.children),
            edits: None,
            parent: self.parent.as_deref().map(sign),
            maps: all(&self.maps),
            exports: all(&self.exports),
            capture: None,
        }
    }
}

/// A material as the API shows it.
#[derive(Debug, Clone, Serialize)]
pub struct MaterialView {
    /// Its id.
    pub id: String,
    /// Its URL.
    pub url: String,
    /// Size of the blob in bytes.
    pub blob_bytes: usize,
    /// Optimisation resolution R0.
    pub resolution: u32,
    /// The prior's shape.
    pub architecture: ArchitectureView,
    /// Height scale H.
    pub height_scale: f32,
    /// Light scale S.
    pub light_scale: f32,
    /// Specular level F0 (reflectance at normal incidence; 0.04 unless fitted).
    pub specular: f32,
    /// The index of refraction of that level, as glTF and MaterialX name it.
    pub ior: f32,
    /// Input patterns in order.
    pub patterns: Vec<PatternView>,
    /// The same patterns in `--patterns` syntax.
    pub pattern_spec: String,
    /// The photo's detail law above R0 (`null`: maps above R0 continue their own spectrum).
    pub detail: Option<DetailView>,
    /// The final loss of the capture, if recorded.
    pub loss: Option<f64>,
    /// The capture or edit job that produced it (`null` for imports).
    pub capture: Option<String>,
    /// The material it was edited from (`null` for captures and imports, and once that one
    /// is deleted).
    pub parent: Option<String>,
    /// The capture this is a preview of, published while it ran (`null` for results).
    pub preview_of: Option<String>,
    /// The edit that made it, as the worker recorded it (`parent`, `patterns`, `guides`,
    /// `iterations`, `loss`, `parent_loss`); `null` for captures and imports.
    pub edit: Option<serde_json::Value>,
    /// What was recorded with it (class, options...), its loss history and edit aside (see
    /// `links.history` and `edit`).
    pub metadata: serde_json::Value,
    /// When it was stored.
    pub created_at: DateTime<Utc>,
    /// Related URLs.
    pub links: Links,
    /// The same URLs signed, for clients that cannot send a key (`<img>`, texture loaders).
    pub signed: Expiring<Links>,
}

impl MaterialView {
    /// The view of a record whose blob decoded to `material`, its links signed by `signer`.
    pub fn of(record: &MaterialRecord, material: &Material, signer: &Signer) -> Self {
        let capture = record.source_job.map(crate::routes::captures::capture_url);
        let links = Links::of(record.id, capture, record.parent);
        let expires_at = signer.expiry(Utc::now());
        let mut metadata = record.metadata.clone();
        let mut edit = None;
        if let Some(m) = metadata.as_object_mut() {
            m.remove(HISTORY_KEY);
            edit = m.remove(EDIT_KEY).filter(|e| !e.is_null());
        }
        Self {
            id: record.id.to_string(),
            blob_bytes: record.blob.len(),
            resolution: material.r0,
            architecture: ArchitectureView {
                inputs: material.arch.inputs,
                channels: material.arch.channels,
                kernel: material.arch.kernel,
            },
            height_scale: material.height_scale,
            light_scale: material.light_scale,
            specular: material.specular,
            ior: swatch_core::render::specular_ior(material.specular),
            patterns: material.patterns.iter().map(PatternView::of).collect(),
            pattern_spec: patterns::format_list(&material.patterns),
            detail: material.detail.as_ref().map(DetailView::of),
            loss: record.loss,
            capture: record.source_job.map(|j| j.to_string()),
            parent: record.parent.map(|p| p.to_string()),
            preview_of: record.preview_of.map(|j| j.to_string()),
            edit,
            metadata,
            created_at: record.created_at,
            signed: Expiring {
                expires_at,
                links: links.signed(signer, record.tenant, expires_at),
            },
            url: links.this.clone(),
            links,
        }
    }
}

/// Why a material could not be found or read.
#[derive(Debug, thiserror::Error)]
pub enum LookupError {
    /// No such material for this tenant.
    #[error("no material {0}")]
    NotFound(String),
    /// The stored blob does not decode (written by an incompatible version?).
    #[error("stored material {id} is unreadable: {reason}")]
    Corrupt {
        /// The material.
        id: String,
        /// Why.
        reason: String,
    },
    /// The store failed.
    #[error(transparent)]
    Store(StoreError),
}

impl LookupError {
    /// The answer.
    pub fn problem(&self) -> Problem {
        match self {
            Self::NotFound(_) => Problem::not_found(self.to_string()),
            Self::Corrupt { .. } => Problem::internal(self),
            Self::Store(e) => Problem::store(e),
        }
    }
}

crate::problem_response!(LookupError);

/// The tenant's material `id` and its decoded blob; malformed ids and other tenants'
/// materials are [`LookupError::NotFound`].
pub async fn find(
    store: &Store,
    tenant: TenantId,
    id: &str,
) -> Result<(MaterialRecord, Material), LookupError> {
    let not_found = || LookupError::NotFound(id.chars().take(64).collect());
    let mid: MaterialId = id.parse().map_err(|_| not_found())?;
    let record = match store.get_material(mid, tenant).await {
        Ok(r) => r,
        Err(StoreError::NotFound) => return Err(not_found()),
        Err(e) => return Err(LookupError::Store(e)),
    };
    let material = blob_format::decode(&record.blob).map_err(|e| LookupError::Corrupt {
        id: record.id.to_string(),
        reason: e.to_string(),
    })?;
    Ok((record, material))
}
