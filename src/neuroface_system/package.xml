<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>neuroface_system</name>
  <version>0.1.0</version>
  <description>The whole head composed (face, neck, renderer; the simulator node) and the neuroface command line.</description>
  <maintainer email="neuroface@example.org">neuroface maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>neuroface_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>neuroface</exec_depend>
  <exec_depend>face_perception</exec_depend>
  <exec_depend>face_sim</exec_depend>
  <exec_depend>face_controller</exec_depend>
  <exec_depend>neck_controller</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
