<?xml version="1.0" encoding="UTF-8" ?>
<!-- bench/dds_hop over UDPv4 loopback only: the participant profile disables Fast DDS's builtin
     transports (UDPv4 + shared memory) and adds one UDPv4 transport; data sharing is off in the
     sensor profiles. Profiles are those of deploy/dds/swiftlet_qos.xml (participant lease, sensor)
     otherwise; only what bench/dds_hop uses is here. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>bench_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="swiftlet_participant">
      <rtps>
        <userTransports><transport_id>bench_udpv4</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>0</sec><nanosec>300000000</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>50000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- sensor: newest sample wins; a late sample is worth less than a lost one. -->
    <data_writer profile_name="sensor">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="sensor">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

  </profiles>
</dds>
