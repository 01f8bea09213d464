<?xml version="1.0"?>
<!-- The Robotics Research K-1207i of Sec. 6.2 (English & Maciejewski, "Failure Tolerance
     through Active Braking"), written as a URDF from its D-H table (Tables 2-4, the same
     numbers as k1207i.toml). Link k is D-H frame k-1 turned through q_k, so joint k
     turns about its own z after the origin of D-H row k-1: xyz = (a, 0, d), rpy =
     (alpha, 0, 0); 1.5707963267948966 is pi/2 to double precision (read as exact).
     Centres of mass are Table 4's, moved from frame k into link k. The paper gives no
     inertias, so there are none. robots/k1207i_urdf.toml adds gravity (9.8, 0, 0). -->
<robot name="k1207i">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="-0.1016 -0.003 0" rpy="0 0 0"/>
      <mass value="19.051"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141" upper="3.141" effort="0" velocity="0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.1016 -0.3239 0" rpy="0 0 0"/>
      <mass value="9.299"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <origin xyz="-0.1016 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.051" upper="-0.0543" effort="0" velocity="0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-0.0857 0.0064 0.5461" rpy="0 0 0"/>
      <mass value="11.113"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <origin xyz="0.1016 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="0" effort="0" velocity="0"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.0857 -0.32 0" rpy="0 0 0"/>
      <mass value="5.897"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <origin xyz="-0.0857 0 0.5461" rpy="-1.5707963267948966 0 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.051" upper="0" effort="0" velocity="0"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="-0.0591 0.0127 0.5461" rpy="0 0 0"/>
      <mass value="4.536"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <origin xyz="0.0857 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="0" velocity="0"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0.0591 -0.1219 0" rpy="0 0 0"/>
      <mass value="2.381"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <origin xyz="-0.0591 0 0.5461" rpy="-1.5707963267948966 0 0"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="0.61" effort="0" velocity="0"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.15780000000000002" rpy="0 0 0"/>
      <mass value="0.325"/>
    </inertial>
  </link>
  <joint name="joint7" type="revolute">
    <origin xyz="0.0591 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="link6"/>
    <child link="link7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="0" velocity="0"/>
  </joint>
  <link name="hand"/>
  <joint name="hand_joint" type="fixed">
    <origin xyz="0 0 0.1778" rpy="0 0 0"/>
    <parent link="link7"/>
    <child link="hand"/>
  </joint>
</robot>
