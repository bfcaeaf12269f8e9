# The forward primitive in real time with mocap over NatNet: the mocap is a mock Motive server
# (output: natnet) sending NatNet 4.1 frames on loopback unicast, and swiftlet_natnet turns them
# into mocap/pose, as on a real flight (docs/natnet.md). Real time only: a UDP hop has no
# lockstep barrier. UDP ports 6520 (command) and 6521 (data), below every test domain's DDS ports.
description: forward rest to rest in real time, mocap over NatNet (mock Motive server -> ingest)
mode: realtime
flightplan: flightplans/forward.yaml
controller: pid
timeout_s: 20
settle_s: 1.5
arena: {min: [-6, -6, -4], max: [6, 6, 0.5]}
components:
  plant: {}
  mocap:
    params: params/mocap.yaml
    set: {output: natnet, natnet.destination: 127.0.0.1, natnet.local_address: 127.0.0.1,
          natnet.command_port: 6520, natnet.data_port: 6521}
  natnet:
    params: params/natnet.yaml
    set: {natnet.connection: unicast, natnet.server_address: 127.0.0.1, natnet.local_address: 127.0.0.1,
          natnet.command_port: 6520, natnet.data_port: 6521, natnet.connect_retry_s: 0.2,
          natnet.server_clock: system}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  natnet_hop_us.p50: {min: 1, max: 20000}
  legs[1].min_distance_m: {max: 0.15}
