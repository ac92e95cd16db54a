#!/usr/bin/env python3
"""Checks the frames of a firmware-in-the-loop run with an independent decoder (scapy).

Usage: check_pcap.py PCAP TICKS
QEMU's filter-dump wrote every Ethernet frame between the host and the image. Each IPv4
and UDP checksum must equal the one scapy computes, the ARP exchange must be a request from
the host and a well-formed reply from the board, every UDP datagram must be exactly one
authenticated frame (sync A5 5A, version 3, reserved 0, header + payload + tag = the
datagram), the host's the handshake's hellos and TICKS measurements, the board's its
welcomes, TICKS answers and any heartbeats.
"""
import struct
import sys

from scapy.all import ARP, IP, UDP, Ether, rdpcap

BOARD_IP, HOST_IP = "10.0.0.2", "10.0.0.1"


def recomputed(packet, layer):
    copy = Ether(bytes(packet))
    del copy[layer].chksum
    return Ether(bytes(copy))[layer].chksum


def main():
    path, ticks = sys.argv[1], int(sys.argv[2])
    frames = rdpcap(path)
    failures = []
    to_board = to_host = arp_replies = 0
    types = {}  # (direction, type) -> count
    for n, packet in enumerate(frames):
        if ARP in packet:
            a = packet[ARP]
            if a.op == 2:
                arp_replies += 1
                if a.psrc != BOARD_IP or a.pdst != HOST_IP or a.hwsrc != packet[Ether].src:
                    failures.append("frame %d: ARP reply %s" % (n, a.summary()))
            continue
        if IP not in packet or UDP not in packet:
            failures.append("frame %d: neither ARP nor UDP/IPv4: %s" % (n, packet.summary()))
            continue
        ip, udp = packet[IP], packet[UDP]
        if ip.chksum != recomputed(packet, IP):
            failures.append("frame %d: IPv4 checksum %#06x, scapy computes %#06x" % (n, ip.chksum, recomputed(packet, IP)))
        if udp.chksum != recomputed(packet, UDP):
            failures.append("frame %d: UDP checksum %#06x, scapy computes %#06x" % (n, udp.chksum, recomputed(packet, UDP)))
        if ip.len != 20 + udp.len or ip.flags != "DF" or ip.frag != 0:
            failures.append("frame %d: IPv4 length %d for UDP length %d, flags %s" % (n, ip.len, udp.len, ip.flags))
        payload = bytes(udp.payload)[: udp.len - 8]
        if len(payload) < 28 or payload[:3] != b"\xa5\x5a\x03" or payload[5] != 0:
            failures.append("frame %d: the UDP payload is not an authenticated frame: %s" % (n, payload[:6].hex()))
            continue
        (length,) = struct.unpack_from("<H", payload, 6)
        if len(payload) != 20 + length + 8:
            failures.append("frame %d: a datagram of %d bytes for a frame of %d" % (n, len(payload), 28 + length))
        kind = payload[3]
        if kind == 2 and struct.unpack_from("<I", payload, 24)[0] & 2:
            kind = "heartbeat"
        if ip.dst == BOARD_IP and udp.dport == 7700:
            to_board += 1
            types[("to board", kind)] = types.get(("to board", kind), 0) + 1
        elif ip.src == BOARD_IP and udp.sport == 7700 and ip.dst == HOST_IP:
            to_host += 1
            types[("to host", kind)] = types.get(("to host", kind), 0) + 1
        else:
            failures.append("frame %d: unexpected addresses %s" % (n, packet.summary()))
    print("check_pcap: %d frames: %d datagrams to the board, %d to the host, %d ARP replies; by type: %s"
          % (len(frames), to_board, to_host, arp_replies, types))
    hellos, welcomes = types.get(("to board", 3), 0), types.get(("to host", 4), 0)
    if types.get(("to board", 1), 0) != ticks or types.get(("to host", 2), 0) != ticks or arp_replies != 1:
        failures.append("expected %d measurements and answers and one ARP reply" % ticks)
    if hellos < 1 or welcomes < 1 or welcomes > hellos:
        failures.append("expected a handshake: %d hellos, %d welcomes" % (hellos, welcomes))
    if to_board != ticks + hellos or to_host != ticks + welcomes + types.get(("to host", "heartbeat"), 0):
        failures.append("datagrams of another kind")
    for f in failures[:20]:
        print("FAIL", f)
    sys.exit(1 if failures else 0)


main()
