//! A MaterialX 1.39 document: a `standard_surface` fed by `image` nodes (base colour in
//! sRGB, roughness, an OpenGL tangent-space normal map through `normalmap`), a `displacement`
//! shader from the height map, and the `surfacematerial` joining them. Textures are named by
//! relative file name and wrap (`periodic`), so the tile repeats.

use std::fmt::Write;

use super::About;
use super::files::Texture;
use crate::render::NormalConvention;

/// MaterialX's own version of the syntax written here.
const VERSION: &str = "1.39";

/// The textures a document names: base colour, roughness, normal (OpenGL), height.
pub(crate) const TEXTURES: [Texture; 4] = [
    Texture::Albedo,
    Texture::Roughness,
    Texture::Normal(NormalConvention::OpenGl),
    Texture::Height,
];

/// Escapes a value for an XML attribute.
fn attr(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A MaterialX element name from a package name: letters, digits and `_` only (MaterialX's
/// rule), never empty and never starting with a digit, since it follows a prefix.
fn element_name(name: &str) -> String {
    name.chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect()
}

/// One `image` node reading `texture` as `kind` (`color3`, `float`, `vector3`).
fn image(out: &mut String, node: &str, kind: &str, texture: Texture) {
    let colorspace = if texture.color_space() == "srgb" {
        " colorspace=\"srgb_texture\""
    } else {
        ""
    };
    let _ = write!(
        out,
        "    <image name=\"{node}\" type=\"{kind}\">\n\
         \x20     <input name=\"file\" type=\"filename\" value=\"{}\"{colorspace} />\n\
         \x20     <input name=\"uaddressmode\" type=\"string\" value=\"periodic\" />\n\
         \x20     <input name=\"vaddressmode\" type=\"string\" value=\"periodic\" />\n\
         \x20   </image>\n",
        attr(texture.file_name()),
    );
}

/// The document text for the material described by `about`.
pub(crate) fn document(about: &About) -> String {
    let n = element_name(&about.name);
    let (ng, sr, ds, mat) = (
        format!("NG_{n}"),
        format!("SR_{n}"),
        format!("DS_{n}"),
        format!("M_{n}"),
    );
    let [albedo, roughness, normal, height] = TEXTURES;
    let range = about.height_range();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<materialx version=\"{VERSION}\" colorspace=\"lin_rec709\">"
    );
    let _ = writeln!(
        x,
        "  <!-- Swatch material: {}x{} maps of one tile, which covers a square of side {} \
         capture-plane units (the photo covers a plane of side 4). -->",
        about.size,
        about.size,
        super::TILE_SIZE
    );
    let _ = writeln!(x, "  <nodegraph name=\"{ng}\">");
    image(&mut x, "base_color_image", "color3", albedo);
    image(&mut x, "roughness_image", "float", roughness);
    image(&mut x, "normal_image", "vector3", normal);
    image(&mut x, "height_image", "float", height);
    x.push_str(
        "    <normalmap name=\"normal_map\" type=\"vector3\">\n\
         \x20     <input name=\"in\" type=\"vector3\" nodename=\"normal_image\" />\n\
         \x20   </normalmap>\n\
         \x20   <output name=\"base_color_out\" type=\"color3\" nodename=\"base_color_image\" />\n\
         \x20   <output name=\"roughness_out\" type=\"float\" nodename=\"roughness_image\" />\n\
         \x20   <output name=\"normal_out\" type=\"vector3\" nodename=\"normal_map\" />\n\
         \x20   <output name=\"height_out\" type=\"float\" nodename=\"height_image\" />\n\
         \x20 </nodegraph>\n",
    );
    // standard_surface's specular_roughness is perceptual (alpha = r²) like the renderer's;
    // specular 1 with IOR (1 + √F0)/(1 − √F0) is the renderer's specular level F0 (1.5 at
    // SPEC.md's 0.04).
    let _ = write!(
        x,
        "  <standard_surface name=\"{sr}\" type=\"surfaceshader\">\n\
         \x20   <input name=\"base\" type=\"float\" value=\"1\" />\n\
         \x20   <input name=\"base_color\" type=\"color3\" nodegraph=\"{ng}\" output=\"base_color_out\" />\n\
         \x20   <input name=\"metalness\" type=\"float\" value=\"0\" />\n\
         \x20   <input name=\"specular\" type=\"float\" value=\"1\" />\n\
         \x20   <input name=\"specular_IOR\" type=\"float\" value=\"{ior}\" />\n\
         \x20   <input name=\"specular_roughness\" type=\"float\" nodegraph=\"{ng}\" output=\"roughness_out\" />\n\
         \x20   <input name=\"normal\" type=\"vector3\" nodegraph=\"{ng}\" output=\"normal_out\" />\n\
         \x20 </standard_surface>\n",
        ior = about.ior(),
    );
    let _ = write!(
        x,
        "  <displacement name=\"{ds}\" type=\"displacementshader\" doc=\"Height 0..1 spans \
         {range} capture-plane units when one UV tile spans {tile} units; scale it by your tile \
         size / {tile}.\">\n\
         \x20   <input name=\"displacement\" type=\"float\" nodegraph=\"{ng}\" output=\"height_out\" />\n\
         \x20   <input name=\"scale\" type=\"float\" value=\"{range}\" />\n\
         \x20 </displacement>\n",
        tile = super::TILE_SIZE,
    );
    let _ = write!(
        x,
        "  <surfacematerial name=\"{mat}\" type=\"material\">\n\
         \x20   <input name=\"surfaceshader\" type=\"surfaceshader\" nodename=\"{sr}\" />\n\
         \x20   <input name=\"displacementshader\" type=\"displacementshader\" nodename=\"{ds}\" />\n\
         \x20 </surfacematerial>\n\
         </materialx>\n"
    );
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::package::Preset;

    fn about(name: &str) -> About {
        About {
            name: name.into(),
            size: 64,
            preset: Preset::Unreal,
            r0: 64,
            height_scale: -96.0,
            specular: crate::render::DEFAULT_SPECULAR,
        }
    }

    #[test]
    fn the_document_wires_every_map_and_names_its_files() {
        let d = document(&about("oak-board_2"));
        assert!(d.starts_with("<?xml"));
        assert!(d.contains("<materialx version=\"1.39\""));
        for f in ["albedo.png", "roughness.png", "normal_gl.png", "height.png"] {
            assert!(d.contains(&format!("value=\"{f}\"")), "{f}");
        }
        assert!(
            !d.contains("normal_dx"),
            "MaterialX takes OpenGL normals whatever the preset"
        );
        assert!(d.contains("value=\"albedo.png\" colorspace=\"srgb_texture\""));
        assert!(d.contains("<surfacematerial name=\"M_oak_board_2\""));
        assert!(d.contains("nodename=\"SR_oak_board_2\""));
        assert!(d.contains("nodename=\"DS_oak_board_2\""));
        assert!(d.contains("<normalmap name=\"normal_map\""));
        // |H| / 192: the sign of H does not matter, exported height is already flipped.
        assert!(
            d.contains("name=\"scale\" type=\"float\" value=\"0.5\""),
            "{d}"
        );
        assert_eq!(d.matches("periodic").count(), 8);
        assert!(d.contains("name=\"specular_IOR\" type=\"float\" value=\"1.5\""));
        let shiny = document(&About {
            specular: 0.25,
            ..about("oak")
        });
        assert!(
            shiny.contains("name=\"specular_IOR\" type=\"float\" value=\"3\""),
            "F0 = 0.25 is IOR 3: {shiny}"
        );
    }

    #[test]
    fn names_are_escaped_and_made_valid() {
        let d = document(&about("a\"b<c>--d"));
        assert!(d.contains("M_a_b_c___d"));
        assert!(!d.contains("a\"b"));
        assert!(!d.contains("<c>"));
        assert_eq!(
            d.matches("--").count(),
            2,
            "only the comment's own delimiters: {d}"
        );
    }
}
