//! Robot description packages without ROS (issue 23): `package://NAME/...`
//! mesh URIs resolved from `package.xml`, folder names, `--package-path`
//! and `ROS_PACKAGE_PATH`; STL (binary and ASCII), OBJ and COLLADA meshes
//! read for the tip of a last link whose only geometry is a mesh; a tip
//! marker on the last joint set aside; the mesh size bound.
//!
//! The test package `urdf/robots/packages/mesh_arm_src/` is a package named
//! `mesh_arm_description` in a folder named otherwise: three links of
//! 0.40, 0.30 and 0.12 m drawn only by meshes.

use std::path::{Path, PathBuf};

use pdff::error::MorphologyError;
use pdff::model::{Morphology, Note, ShapeGeometry};
use pdff::study::{Session, SessionConfig};

use crate::common::root;

fn package() -> PathBuf {
    root().join("urdf/robots/packages/mesh_arm_src")
}

fn mesh_arm() -> PathBuf {
    package().join("urdf/mesh_arm.urdf")
}

/// The loader without the environment's ROS_PACKAGE_PATH.
fn loader() -> pdff::model::Loader {
    Morphology::loader().ros_package_path(None)
}

fn mesh_files(m: &Morphology) -> Vec<Option<PathBuf>> {
    m.links()
        .iter()
        .flat_map(|l| &l.shapes)
        .filter_map(|s| match &s.geometry {
            ShapeGeometry::Mesh { file, .. } => Some(file.clone()),
            _ => None,
        })
        .collect()
}

fn packages_note(m: &Morphology) -> String {
    m.info()
        .notes
        .iter()
        .find_map(|n| matches!(n, Note::PackagesFound { .. }).then(|| n.to_string()))
        .unwrap_or_default()
}

fn assert_close(got: f64, want: f64, what: &str) {
    assert!((got - want).abs() < 1e-6, "{what}: {got} vs {want}");
}

/// A one-joint arm whose only link is drawn by the mesh `filename` with `extra`
/// attributes (a scale), written into `dir`.
fn one_link_with_mesh(dir: &Path, filename: &str, extra: &str) -> PathBuf {
    let urdf = format!(
        r#"<robot name="one"><link name="base"/>
        <joint name="j" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
        <link name="arm"><visual><geometry><mesh filename="{filename}" {extra}/></geometry></visual></link>
        </robot>"#
    );
    let path = dir.join("one.urdf");
    std::fs::write(&path, urdf).unwrap();
    path
}

#[test]
fn the_test_package_is_found_by_its_package_xml_and_its_hand_mesh_ends_the_arm() {
    let m = loader().file(mesh_arm()).unwrap();
    assert_eq!(m.tip_link(), "hand");
    let lengths = m.lengths();
    for (got, want) in lengths.iter().zip([0.40, 0.30, 0.12]) {
        assert_close(*got, want, "link length");
    }
    assert_close(m.total_length(), 0.82, "reach");
    // Every mesh resolved into the package folder, whose name is not the
    // package's.
    let files = mesh_files(&m);
    assert_eq!(files.len(), 3, "one visual per link");
    for f in &files {
        let f = f.as_ref().expect("resolved");
        assert!(
            f.starts_with(package().canonicalize().unwrap()),
            "{}",
            f.display()
        );
        assert!(f.is_file());
    }
    let note = packages_note(&m);
    assert!(
        note.contains("'mesh_arm_description'") && note.contains("package.xml"),
        "{note}"
    );
    assert!(m.info().notes.iter().any(|n| matches!(
        n,
        Note::TipFromGeometry { link, shape: "mesh", .. } if link == "hand"
    )));
}

#[test]
fn the_mesh_arm_learns_to_within_five_percent_of_its_reach() {
    let m = loader().file(mesh_arm()).unwrap();
    // 0.6 of the reach, up and to the side.
    let target = [0.3, 0.4];
    let record = Session::new(&m, target, SessionConfig::default(), 1)
        .unwrap()
        .run(&mut [])
        .unwrap();
    let relative = record.final_error / m.total_length();
    println!(
        "mesh_arm final error {} m = {:.2} % of reach",
        record.final_error,
        100.0 * relative
    );
    assert!(
        relative < 0.05,
        "final error {} of reach {}",
        record.final_error,
        m.total_length()
    );
}

#[test]
fn a_tool_frame_on_the_last_joint_marks_no_tip_and_the_mesh_does() {
    let m = loader().file(package().join("urdf/mesh_arm_tool0.urdf")).unwrap();
    assert_close(m.total_length(), 0.82, "reach");
    assert_eq!(m.tip_link(), "hand");
    let notes = &m.info().notes;
    assert!(notes.iter().any(|n| matches!(
        n,
        Note::TipMarkerAtJoint { marker, joint } if marker == "tool0" && joint == "wrist"
    )));
    assert!(
        notes
            .iter()
            .any(|n| matches!(n, Note::TipFromGeometry { shape: "mesh", .. }))
    );
}

#[test]
fn a_tool_frame_on_the_last_joint_is_still_refused_when_there_is_no_geometry() {
    // Without a mesh (the package not found), the marker is all there is,
    // and a zero-length last link is refused, as before.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(package().join("urdf/mesh_arm_tool0.urdf")).unwrap();
    let lonely = dir.path().join("lonely.urdf");
    std::fs::write(&lonely, text).unwrap();
    let e = loader().file(&lonely).unwrap_err();
    assert!(e.to_string().contains("zero length"), "{e}");
}

#[test]
fn a_copy_without_its_package_says_how_to_give_the_package_folder() {
    let dir = tempfile::tempdir().unwrap();
    let lonely = dir.path().join("mesh_arm.urdf");
    std::fs::copy(mesh_arm(), &lonely).unwrap();
    let e = loader().file(&lonely).unwrap_err();
    match &e {
        MorphologyError::MeshTipUnavailable { link, mesh, why } => {
            assert_eq!(link, "hand");
            assert_eq!(mesh, "package://mesh_arm_description/meshes/hand.obj");
            assert_eq!(
                why,
                "no package 'mesh_arm_description' was found (give its folder with `package_path` mesh_arm_description=DIR, or set ROS_PACKAGE_PATH)"
            );
        }
        other => panic!("{other}"),
    }
    // Given the folder, or through ROS_PACKAGE_PATH (a folder of packages),
    // the same arm.
    let given = loader()
        .package_path("mesh_arm_description", package())
        .file(&lonely)
        .unwrap();
    assert_close(given.total_length(), 0.82, "reach");
    assert!(packages_note(&given).contains("(`package_path`)"));
    let ros_path =
        std::env::join_paths([dir.path().join("nothing"), root().join("urdf/robots/packages")]).unwrap();
    let from_env = Morphology::loader()
        .ros_package_path(Some(ros_path.to_str().unwrap()))
        .file(&lonely)
        .unwrap();
    assert_close(from_env.total_length(), 0.82, "reach");
    assert!(packages_note(&from_env).contains("ROS_PACKAGE_PATH"));
}

#[test]
fn a_package_path_given_wins_over_the_package_xml() {
    // Another package folder with a longer hand: the folder given is used.
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("meshes")).unwrap();
    for f in ["upper_arm.stl", "forearm.stl"] {
        std::fs::copy(
            package().join("meshes").join(f),
            dir.path().join("meshes").join(f),
        )
        .unwrap();
    }
    std::fs::write(
        dir.path().join("meshes/hand.obj"),
        "v 0 -0.01 -0.01\nv 0.2 -0.01 -0.01\nv 0.2 0.01 0.01\nv 0 0.01 0.01\nf 1 2 3\nf 1 3 4\n",
    )
    .unwrap();
    let m = loader()
        .package_path("mesh_arm_description", dir.path())
        .file(mesh_arm())
        .unwrap();
    assert_close(m.lengths()[2], 0.2, "hand");
}

#[test]
fn a_folder_named_after_the_package_is_found_above_or_beside_the_urdf() {
    let dir = tempfile::tempdir().unwrap();
    // A strip along x, symmetric about it.
    let mesh = "v 0 -0.01 0\nv 0.25 -0.01 0\nv 0.25 0.01 0\nv 0 0.01 0\nf 1 2 3\nf 1 3 4\n";
    // A workspace: ws/src/my_robot/meshes/a.obj and ws/src/my_robot_urdf/one.urdf.
    let beside = dir.path().join("ws/src");
    std::fs::create_dir_all(beside.join("my_robot/meshes")).unwrap();
    std::fs::create_dir_all(beside.join("my_robot_urdf")).unwrap();
    std::fs::write(beside.join("my_robot/meshes/a.obj"), mesh).unwrap();
    let urdf = one_link_with_mesh(
        &beside.join("my_robot_urdf"),
        "package://my_robot/meshes/a.obj",
        "",
    );
    let m = loader().file(&urdf).unwrap();
    assert_close(m.total_length(), 0.25, "reach");
    assert!(packages_note(&m).contains("beside"), "{}", packages_note(&m));
    // my_robot/urdf/one.urdf, no package.xml: the ancestor named my_robot.
    std::fs::create_dir_all(beside.join("my_robot/urdf")).unwrap();
    let urdf = one_link_with_mesh(
        &beside.join("my_robot/urdf"),
        "package://my_robot/meshes/a.obj",
        "",
    );
    let m = loader().file(&urdf).unwrap();
    assert_close(m.total_length(), 0.25, "reach");
    assert!(packages_note(&m).contains("above"), "{}", packages_note(&m));
}

#[test]
fn binary_and_ascii_stl_obj_and_collada_meshes_give_the_tip_with_their_scale() {
    let dir = tempfile::tempdir().unwrap();
    let meshes = package().join("meshes");
    // The package's binary STL (0.40 m), ASCII STL (0.30 m) and OBJ (0.12 m).
    for (file, length) in [("upper_arm.stl", 0.40), ("forearm.stl", 0.30), ("hand.obj", 0.12)] {
        let urdf = one_link_with_mesh(dir.path(), &meshes.join(file).to_string_lossy(), "");
        assert_close(loader().file(&urdf).unwrap().total_length(), length, file);
        // A scale of 2 along the mesh's x doubles the link; along y, nothing.
        let urdf = one_link_with_mesh(
            dir.path(),
            &meshes.join(file).to_string_lossy(),
            r#"scale="2 3 1""#,
        );
        assert_close(loader().file(&urdf).unwrap().total_length(), 2.0 * length, file);
    }
    assert!(
        !std::fs::read(meshes.join("upper_arm.stl"))
            .unwrap()
            .starts_with(b"solid")
    );
    assert!(
        std::fs::read(meshes.join("forearm.stl"))
            .unwrap()
            .starts_with(b"solid")
    );
    // COLLADA: a strip reaching 0.35 m along x, as a file:// URI.
    let dae = dir.path().join("a.dae");
    std::fs::write(&dae, collada_triangle(0.35)).unwrap();
    let urdf = one_link_with_mesh(dir.path(), &format!("file://{}", dae.display()), "");
    assert_close(loader().file(&urdf).unwrap().total_length(), 0.35, "a.dae");
}

#[test]
fn meshes_larger_than_the_bound_are_not_read_and_cannot_give_the_tip() {
    // The forearm's ASCII STL is 1,715 bytes, the hand's OBJ 291.
    let m = loader().max_mesh_bytes(1000).file(mesh_arm()).unwrap();
    assert_close(m.total_length(), 0.82, "reach");
    let forearm = &m.links()[1].shapes;
    assert!(matches!(
        &forearm[0].geometry,
        ShapeGeometry::Mesh { file: None, .. }
    ));
    assert!(m.info().notes.iter().any(|n| matches!(
        n,
        Note::MeshesTooLarge { meshes, count: 1, max_bytes: 1000 } if meshes.contains("forearm.stl")
    )));
    match loader().max_mesh_bytes(100).file(mesh_arm()).unwrap_err() {
        MorphologyError::MeshTipUnavailable { why, .. } => {
            assert!(why.contains("(`max_mesh_bytes`)"), "{why}")
        }
        other => panic!("{other}"),
    }
}

#[test]
fn a_mesh_that_is_no_mesh_is_refused_as_the_tip() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("broken.stl"),
        "solid x\nfacet normal 0 0 1\nnot a vertex\n",
    )
    .unwrap();
    let urdf = one_link_with_mesh(dir.path(), "broken.stl", "");
    match loader().file(&urdf).unwrap_err() {
        MorphologyError::MeshTipUnavailable { why, .. } => {
            assert!(why.contains("could not be read"), "{why}")
        }
        other => panic!("{other}"),
    }
}

#[test]
fn gazebo_blocks_are_one_note_not_nameless_materials() {
    let m = loader().file(root().join("urdf/robots/rrbot.urdf")).unwrap();
    let notes: Vec<String> = m.info().notes.iter().map(ToString::to_string).collect();
    assert!(
        notes
            .iter()
            .any(|n| n.contains("Gazebo extension elements ignored: ")),
        "{notes:?}"
    );
    assert!(
        !m.info()
            .notes
            .iter()
            .any(|n| matches!(n, Note::UnnamedMaterial { .. })),
        "{notes:?}"
    );
}

#[test]
fn a_file_with_only_a_prismatic_joint_says_what_was_set_aside() {
    let urdf = r#"<robot name="s"><link name="base"/><link name="carriage"/>
      <joint name="slider" type="prismatic"><parent link="base"/><child link="carriage"/>
        <axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>"#;
    let e = Morphology::from_urdf_str(urdf).unwrap_err();
    assert_eq!(
        e.to_string(),
        "no revolute or continuous joint to move (ignored: prismatic 'slider')"
    );
}

/// A COLLADA document with a strip of two triangles from the origin to `x`
/// along x, symmetric about it.
fn collada_triangle(x: f64) -> String {
    format!(
        r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="g" name="g">
      <mesh>
        <source id="g-pos">
          <float_array id="g-pos-array" count="12">0 -0.01 0 {x} -0.01 0 {x} 0.01 0 0 0.01 0</float_array>
          <technique_common>
            <accessor source="#g-pos-array" count="4" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="g-vtx"><input semantic="POSITION" source="#g-pos"/></vertices>
        <triangles count="2"><input semantic="VERTEX" source="#g-vtx" offset="0"/><p>0 1 2 0 2 3</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"##
    )
}

/// Copies the test package's files into `to` (its `package.xml`, URDFs and
/// meshes).
fn copy_package(to: &Path) {
    for sub in ["", "urdf", "meshes"] {
        std::fs::create_dir_all(to.join(sub)).unwrap();
        for entry in std::fs::read_dir(package().join(sub)).unwrap().flatten() {
            if entry.path().is_file() {
                std::fs::copy(entry.path(), to.join(sub).join(entry.file_name())).unwrap();
            }
        }
    }
}

#[test]
fn ros_package_path_finds_packages_deeper_in_a_workspace_but_not_inside_another_package() {
    // A workspace: ws/src/some_repo/mesh_arm_src is the package, two levels
    // below the ROS_PACKAGE_PATH folder ws/src.
    let dir = tempfile::tempdir().unwrap();
    let lonely = dir.path().join("mesh_arm.urdf");
    std::fs::copy(mesh_arm(), &lonely).unwrap();
    let src = dir.path().join("ws/src");
    copy_package(&src.join("some_repo/mesh_arm_src"));
    let found = Morphology::loader()
        .ros_package_path(Some(src.to_str().unwrap()))
        .file(&lonely)
        .unwrap();
    assert_close(found.total_length(), 0.82, "reach");
    assert!(
        packages_note(&found).contains("some_repo"),
        "{}",
        packages_note(&found)
    );
    // Inside another package's folder it is not looked for, as in ROS.
    let other = tempfile::tempdir().unwrap();
    let outer = other.path().join("outer_pkg");
    std::fs::create_dir_all(&outer).unwrap();
    std::fs::write(
        outer.join("package.xml"),
        "<package format=\"3\"><name>outer_pkg</name></package>",
    )
    .unwrap();
    copy_package(&outer.join("mesh_arm_src"));
    let e = Morphology::loader()
        .ros_package_path(Some(other.path().to_str().unwrap()))
        .file(&lonely)
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("no package 'mesh_arm_description' was found"),
        "{e}"
    );
}
