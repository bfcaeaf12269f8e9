#!/usr/bin/env python3
"""Writes deploy/dds/swiftlet_qos.xml with data sharing off in every writer and reader profile:
what a secured run does (Fast DDS turns data sharing off under DDS-Security), without security,
so that bench/run can tell the two costs apart. The copy is made at run time so that the
profiles have one home.

    qos_no_data_sharing.py IN.xml OUT.xml"""
import sys
import xml.etree.ElementTree as ET

NS = "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"
ET.register_namespace("", NS)
tree = ET.parse(sys.argv[1])
for kind in ("data_writer", "data_reader"):
    for profile in tree.getroot().iter(f"{{{NS}}}{kind}"):
        qos = profile.find(f"{{{NS}}}qos")
        if qos is None:
            qos = ET.SubElement(profile, f"{{{NS}}}qos")
        sharing = qos.find(f"{{{NS}}}data_sharing")
        if sharing is None:
            sharing = ET.SubElement(qos, f"{{{NS}}}data_sharing")
        sharing.clear()
        ET.SubElement(sharing, f"{{{NS}}}kind").text = "OFF"
tree.write(sys.argv[2], encoding="UTF-8", xml_declaration=True)
