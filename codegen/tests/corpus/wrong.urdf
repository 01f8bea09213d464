<robot name="self">
  <link name="base"/>
  <link name="base"/>
  <link name="a"><inertial><mass value="-1"/><inertia ixx="nan" iyy="1e308" izz="1"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 0"/><limit lower="2" upper="1"/></joint>
  <joint name="j2" type="screw"><parent link="a"/><child link="nowhere"/><origin xyz="1e400 0"/></joint>
  <joint name="j3" type="prismatic"><parent link="a"/><child link="a"/><mimic joint="j1"/></joint>
</robot>
