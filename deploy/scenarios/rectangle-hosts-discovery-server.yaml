# rectangle-hosts.yaml with DDS discovery through a Fast DDS discovery server instead of
# multicast (docs/hosts.md, Discovery server): the launcher starts fast-discovery-server on the
# ground (10.77.0.1:11811) and every process finds its peers through it, as on a network that
# does not carry multicast. UDP 6550-6551 for NatNet.
description: rectangle lap on two hosts, DDS discovery through a Fast DDS discovery server
mode: realtime
flightplan: flightplans/rectangle-lap.yaml
controller: pid
timeout_s: 40
settle_s: 0.5
arena: {min: [-4, -4, -4], max: [7, 8, 0.5]}
hosts: {ground: swiftlet-ground, vehicle: swiftlet-vehicle, link: swiftlet-g}
discovery: server
discovery_server: 10.77.0.1:11811
components:
  plant: {}
  mocap:
    host: ground
    params: params/mocap.yaml
    set: {output: natnet, natnet.destination: 10.77.0.2, natnet.local_address: 10.77.0.1,
          natnet.command_port: 6550, natnet.data_port: 6551}
  natnet:
    params: params/natnet.yaml
    set: {natnet.connection: unicast, natnet.server_address: 10.77.0.1, natnet.local_address: 10.77.0.2,
          natnet.command_port: 6550, natnet.data_port: 6551, natnet.connect_retry_s: 0.2,
          natnet.server_clock: system}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  laps.length: {min: 1}
