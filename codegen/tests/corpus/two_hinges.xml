<mujoco model="two_hinges">
  <compiler angle="degree" eulerseq="zyx"/>
  <default>
    <joint axis="0 1 0" damping="0.5"/>
    <default class="wrist">
      <joint range="-90 90"/>
    </default>
  </default>
  <worldbody>
    <body name="shoulder" pos="0 0 0.3" euler="90 0 0">
      <joint name="j1" axis="0 0 1" range="-170 170"/>
      <inertial pos="0.1 0 0" quat="1 0 0 1" mass="2" diaginertia="0.01 0.02 0.02"/>
      <body name="forearm" pos="0.4 0 0" childclass="wrist" xyaxes="0 1 0 -1 0 0">
        <joint name="j2" pos="0.01 0 0"/>
        <inertial pos="0.2 0 0" mass="1" fullinertia="0.01 0.03 0.03 0 0 0"/>
        <body name="hand" pos="0.3 0 0" zaxis="1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
