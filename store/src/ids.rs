//! Typed identifiers (UUIDs) of tenants, API keys, jobs and materials.

use std::fmt;
use std::str::FromStr;

use uuid::Uuid;

macro_rules! id_type {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(
            Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord,
            serde::Serialize, serde::Deserialize,
        )]
        #[serde(transparent)]
        pub struct $name(pub Uuid);

        impl $name {
            /// A fresh, time-ordered (v7) id.
            pub fn new() -> Self {
                Self(Uuid::now_v7())
            }
        }

        impl Default for $name {
            fn default() -> Self {
                Self::new()
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                self.0.hyphenated().fmt(f)
            }
        }

        impl FromStr for $name {
            type Err = uuid::Error;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                Uuid::try_parse(s).map(Self)
            }
        }

        impl $name {
            /// Parses a stored id; a malformed one means the row is corrupt.
            pub(crate) fn from_db(s: &str) -> Result<Self, crate::StoreError> {
                s.parse()
                    .map_err(|_| crate::StoreError::Corrupt(format!("bad {} {s:?}", stringify!($name))))
            }
        }
    };
}

id_type!(
    /// A tenant: the owner of captures and materials, reached through its API keys.
    TenantId
);
id_type!(
    /// An API key (its row, not the secret).
    KeyId
);
id_type!(
    /// A job in the queue (a capture or a render).
    JobId
);
id_type!(
    /// A stored material (blob plus metadata).
    MaterialId
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_round_trip_through_their_text_form() {
        let id = JobId::new();
        let back: JobId = id.to_string().parse().unwrap();
        assert_eq!(id, back);
    }

    #[test]
    fn malformed_ids_are_rejected() {
        assert!("not-a-uuid".parse::<MaterialId>().is_err());
        assert!(MaterialId::from_db("x").is_err());
    }

    #[test]
    fn new_ids_sort_by_creation_time() {
        let a = TenantId::new();
        std::thread::sleep(std::time::Duration::from_millis(2));
        let b = TenantId::new();
        assert!(a < b);
    }
}
