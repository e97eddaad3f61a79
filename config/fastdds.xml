<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS profile: a 16 MB shared-memory segment so that a 640x480 frame fits in one piece
     (the ~512 KB default split frames and cost ~13 ms of latency; measured 2.3-2.7 ms with this). -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>neuroface_shm</transport_id>
      <type>SHM</type>
      <segment_size>16777216</segment_size>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>neuroface_udp</transport_id>
      <type>UDPv4</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="neuroface_participant" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>neuroface_shm</transport_id>
        <transport_id>neuroface_udp</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
