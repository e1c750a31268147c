<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.needlesteer.console</id>
  <name>needlesteer</name>
  <summary>Operator console for robot-assisted duty-cycled needle steering</summary>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <description>
    <p>
      needlesteer plans arc paths for a bevel-tip flexible needle with an Arc-based RRT,
      drives a 6-DOF arm by duty-cycling, and lets the operator correct the tip on a
      rectified camera image while the plan adapts. Without a robot or camera it runs on
      a simulated rig.
    </p>
  </description>
  <launchable type="desktop-id">needlesteer.desktop</launchable>
  <categories><category>Science</category></categories>
</component>
