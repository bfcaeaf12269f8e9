# rectangle-hosts.yaml with the link between the hosts down for 0.5 s mid-lap (docs/hosts.md):
# no NatNet frame reaches the vehicle and no sim/truth reaches the mock Motive server, so the
# estimator predicts, stops trusting its position after outage_s (0.5 s) and guidance holds;
# once the link is up the frames come back, trust returns well within land_after_s (2 s) and
# the lap goes on. UDP 6540-6541 for NatNet.
description: rectangle lap on two hosts, the link down for 0.5 s mid-lap; hold, then resume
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
          natnet.command_port: 6540, natnet.data_port: 6541}
  natnet:
    params: params/natnet.yaml
    set: {natnet.connection: unicast, natnet.server_address: 10.77.0.1, natnet.local_address: 10.77.0.2,
          natnet.command_port: 6540, natnet.data_port: 6541, natnet.connect_retry_s: 0.2,
          natnet.server_clock: system}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
faults:
  - {at_s: 6.0, link_down: 0.5}
expect:
  outcome: completed
  laps.length: {min: 1}
