# One rectangle lap in real time with the ground and the vehicle on two hosts (docs/hosts.md):
# the launcher, the recorder and the mock Motive server (mocap, output: natnet) on the ground
# (10.77.0.1), the NatNet ingest and the onboard pipeline on the vehicle (10.77.0.2), joined only
# by the veth pair that tests/integration/hosts.sh makes. NatNet 4.1 unicast on UDP 6530
# (command) and 6531 (data), below every test domain's DDS ports; DDS on UDP only.
description: rectangle lap in real time, ground and vehicle on two hosts, mocap over NatNet
mode: realtime
flightplan: flightplans/rectangle-lap.yaml
controller: pid
timeout_s: 40
settle_s: 0.5
arena: {min: [-4, -4, -4], max: [7, 8, 0.5]}
hosts: {ground: swiftlet-ground, vehicle: swiftlet-vehicle, link: swiftlet-g}
components:
  plant: {}
  mocap:
    host: ground
    params: params/mocap.yaml
    set: {output: natnet, natnet.destination: 10.77.0.2, natnet.local_address: 10.77.0.1,
          natnet.command_port: 6530, natnet.data_port: 6531}
  natnet:
    params: params/natnet.yaml
    set: {natnet.connection: unicast, natnet.server_address: 10.77.0.1, natnet.local_address: 10.77.0.2,
          natnet.command_port: 6530, natnet.data_port: 6531, natnet.connect_retry_s: 0.2,
          natnet.server_clock: system}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  natnet_hop_us.p50: {min: 1, max: 20000}
  laps.length: {min: 1}
