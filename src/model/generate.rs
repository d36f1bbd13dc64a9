//! Writing URDF files of planar arms (the files in `urdf/` were written here).

/// Writes the URDF of a straight planar arm with the given link lengths:
/// joints `joint1..jointM` about +z, links `link1..linkM` of uniform density
/// (1 kg per metre, thin-rod inertia) each with a cylinder collision shape of
/// radius `0.01` along the link, revolute limits ±π, and a fixed `tip` link
/// at the end. The arms in `urdf/` were written by this function
/// (`pdff urdf --lengths ...` calls it).
pub fn planar_arm_urdf(name: &str, lengths: &[f64]) -> String {
    const RADIUS: f64 = 0.01;
    const EFFORT: f64 = 50.0;
    const VELOCITY: f64 = 20.0;
    let mut s = String::new();
    let total: f64 = lengths.iter().sum();
    s.push_str("<?xml version=\"1.0\"?>\n");
    s.push_str(&format!(
        "<!-- {name}: planar arm, {} revolute joints about z, total length {total}. \
         Written by pdff::model::planar_arm_urdf. -->\n",
        lengths.len()
    ));
    s.push_str(&format!("<robot name=\"{name}\">\n"));
    s.push_str("  <link name=\"base\"/>\n");
    let mut parent = "base".to_string();
    let mut offset = 0.0;
    for (i, &l) in lengths.iter().enumerate() {
        let n = i + 1;
        let m = l; // 1 kg per metre
        let izz = m * l * l / 12.0;
        let ixx = m * RADIUS * RADIUS / 2.0;
        s.push_str(&format!(
            r#"  <link name="link{n}">
    <inertial>
      <origin xyz="{half} 0 0" rpy="0 0 0"/>
      <mass value="{m}"/>
      <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{izz}" iyz="0" izz="{izz}"/>
    </inertial>
    <visual>
      <origin xyz="{half} 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="{RADIUS}" length="{l}"/></geometry>
    </visual>
    <collision>
      <origin xyz="{half} 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="{RADIUS}" length="{l}"/></geometry>
    </collision>
  </link>
  <joint name="joint{n}" type="revolute">
    <parent link="{parent}"/>
    <child link="link{n}"/>
    <origin xyz="{offset} 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="{EFFORT}" velocity="{VELOCITY}"/>
    <dynamics damping="0" friction="0"/>
  </joint>
"#,
            half = l / 2.0,
        ));
        parent = format!("link{n}");
        offset = l;
    }
    s.push_str(&format!(
        r#"  <link name="tip"/>
  <joint name="tip_joint" type="fixed">
    <parent link="{parent}"/>
    <child link="tip"/>
    <origin xyz="{offset} 0 0" rpy="0 0 0"/>
  </joint>
</robot>
"#
    ));
    s
}

/// [`planar_arm_urdf`] of a user's request (`pdff urdf --name --lengths`),
/// checked: the name of letters, digits, `_`, `-` and `.`; every length a
/// finite number > 0; and the text a valid arm once loaded.
pub fn checked_planar_arm_urdf(name: &str, lengths: &[f64]) -> Result<String, crate::error::Error> {
    use crate::error::ParameterError;
    if name.is_empty()
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
    {
        return Err(ParameterError::new(
            "name",
            format!("'{name}'"),
            "use letters, digits, '_', '-' and '.' only",
        )
        .into());
    }
    if let Some(l) = lengths.iter().find(|l| !(l.is_finite() && **l > 0.0)) {
        return Err(
            ParameterError::new("lengths", l, "every link length must be a finite number > 0").into(),
        );
    }
    let text = planar_arm_urdf(name, lengths);
    crate::model::morphology::Morphology::from_urdf_str(&text).map_err(|source| {
        crate::error::Error::Arm {
            arm: "the arm of these lengths".to_string(),
            source,
        }
    })?;
    Ok(text)
}
