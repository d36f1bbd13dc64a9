//! The URDF's shapes kept on each link, for viewers: in the link's frame
//! (x along the link in the arm's plane, z the plane's normal), visuals
//! first, collision elements for links without visuals, and meshes
//! resolved relative to the URDF file (`package://` URIs: `meshes.rs`).

use pdff::model::{Morphology, ShapeGeometry, ShapeSource};

use crate::common::root;

fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-9)
}

#[test]
fn the_shipped_arms_carry_one_cylinder_along_each_link() {
    let arm = Morphology::from_file(root().join("urdf/human.urdf")).unwrap();
    for link in arm.links() {
        assert_eq!(link.shapes.len(), 1, "{}", link.name);
        let s = &link.shapes[0];
        assert_eq!(s.source, ShapeSource::Visual);
        let ShapeGeometry::Cylinder { radius, length } = s.geometry else {
            panic!("{:?}", s.geometry);
        };
        assert_eq!(radius, 0.01);
        assert!(
            (length - link.length).abs() < 1e-12,
            "{length} vs {}",
            link.length
        );
        // Centred on the link, its axis (z) turned onto the link (x).
        assert!(
            close(s.position, [link.length / 2.0, 0.0, 0.0]),
            "{:?}",
            s.position
        );
        let [x, y, z, w] = s.rotation;
        let axis = [
            2.0 * (x * z + w * y),
            2.0 * (y * z - w * x),
            1.0 - 2.0 * (x * x + y * y),
        ];
        assert!(close(axis, [1.0, 0.0, 0.0]), "{axis:?}");
    }
    assert!(arm.base_shapes().is_empty());
}

/// An arm in the x-z plane (axes along y): the link frames are the plane's,
/// so a visual offset along the URDF's z lands on the plane's y.
#[test]
fn shapes_are_placed_in_the_plane_frame_of_their_link() {
    let urdf = r#"<robot name="vertical">
      <link name="base"><visual><geometry><sphere radius="0.05"/></geometry></visual></link>
      <link name="a"><visual><origin xyz="0.1 0 0.02"/><geometry><box size="0.2 0.03 0.03"/></geometry></visual>
        <collision><geometry><sphere radius="0.5"/></geometry></collision></link>
      <link name="b"><collision><origin xyz="0.05 0 0"/><geometry><sphere radius="0.01"/></geometry></collision></link>
      <link name="bad"><visual><geometry><box size="0 1 1"/></geometry></visual></link>
      <link name="tip"/>
      <joint name="j1" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 1 0"/></joint>
      <joint name="j2" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0.2 0 0"/><axis xyz="0 1 0"/></joint>
      <joint name="f" type="fixed"><parent link="b"/><child link="bad"/><origin xyz="0.1 0 0"/></joint>
      <joint name="t" type="fixed"><parent link="bad"/><child link="tip"/></joint>
    </robot>"#;
    let arm = Morphology::from_urdf_str(urdf).unwrap();
    // A vertical plane: +x towards the tip, the plane's +y world up (+z),
    // and the normal x × y = -y (the axes' opposite).
    assert_eq!(arm.normal(), [0.0, -1.0, 0.0]);
    let a = &arm.links()[0].shapes;
    assert_eq!(a.len(), 1, "visuals only when a link has them");
    assert!(close(a[0].position, [0.1, 0.02, 0.0]), "{:?}", a[0].position);
    let b = &arm.links()[1].shapes;
    assert_eq!(b.len(), 1, "the collision sphere; the zero-size box is skipped");
    assert_eq!(b[0].source, ShapeSource::Collision);
    assert!(close(b[0].position, [0.05, 0.0, 0.0]));
    assert_eq!(arm.base_shapes().len(), 1);
    assert_eq!(
        arm.base_shapes()[0].geometry,
        ShapeGeometry::Sphere { radius: 0.05 }
    );
}

#[test]
fn meshes_are_found_next_to_the_urdf_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("meshes")).unwrap();
    std::fs::write(dir.path().join("meshes/a.stl"), "solid a\nendsolid a\n").unwrap();
    let urdf = r#"<robot name="m">
      <link name="base"/>
      <link name="a"><visual><geometry><mesh filename="meshes/a.stl"/></geometry></visual>
        <visual><geometry><mesh filename="package://no_such_package_of_pdff/meshes/a.stl"/></geometry></visual>
        <visual><geometry><mesh filename="meshes/none.stl" scale="2 2 2"/></geometry></visual></link>
      <link name="tip"/>
      <joint name="j" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
      <joint name="t" type="fixed"><parent link="a"/><child link="tip"/><origin xyz="0.3 0 0"/></joint>
    </robot>"#;
    let path = dir.path().join("m.urdf");
    std::fs::write(&path, urdf).unwrap();
    let arm = Morphology::loader().ros_package_path(None).file(&path).unwrap();
    let files: Vec<Option<std::path::PathBuf>> = arm.links()[0]
        .shapes
        .iter()
        .map(|s| match &s.geometry {
            ShapeGeometry::Mesh { file, .. } => file.clone(),
            other => panic!("{other:?}"),
        })
        .collect();
    assert_eq!(files, vec![Some(dir.path().join("meshes/a.stl")), None, None]);
    // Shapes are not part of what a study's fingerprint hashes.
    let plain = arm.with_link(0, |l| l.shapes.clear()).unwrap();
    assert_eq!(
        serde_json::to_string(&plain).unwrap(),
        serde_json::to_string(&arm).unwrap()
    );
}
