<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>face_sim</name>
  <version>0.1.0</version>
  <description>Muscle-driven layered-skin face model, jaw and eyes, and its offscreen renderer.</description>
  <maintainer email="neuroface@example.org">neuroface maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>neuroface</exec_depend>
  <exec_depend>neck_controller</exec_depend>   <!-- the neck's kinematics, to draw the neck (neck_pose.py) -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
