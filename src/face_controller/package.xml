<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>face_controller</name>
  <version>0.1.0</version>
  <description>FACS Action Units to facial muscle activations: training data, network, evaluation.</description>
  <maintainer email="neuroface@example.org">neuroface maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>neuroface_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>face_perception</exec_depend>
  <exec_depend>face_sim</exec_depend>
  <exec_depend>neuroface</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
