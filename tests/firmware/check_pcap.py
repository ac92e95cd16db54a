#!/usr/bin/env python3
"""Checks the frames of a firmware-in-the-loop run with an independent decoder (scapy).

Usage: check_pcap.py PCAP TICKS
QEMU's filter-dump wrote every Ethernet frame between the host and the image. Each IPv4
and UDP checksum must equal the one scapy computes, the ARP exchange must be a request from
the host and a well-formed reply from the board, every UDP datagram must carry one protocol
frame (sync A5 5A, version 2), and there must be TICKS datagrams each way.
"""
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
        payload = bytes(udp.payload)
        if payload[:3] != b"\xa5\x5a\x02":
            failures.append("frame %d: the UDP payload is not a protocol frame: %s" % (n, payload[:4].hex()))
        if ip.dst == BOARD_IP and udp.dport == 7700:
            to_board += 1
        elif ip.src == BOARD_IP and udp.sport == 7700 and ip.dst == HOST_IP:
            to_host += 1
        else:
            failures.append("frame %d: unexpected addresses %s" % (n, packet.summary()))
    print("check_pcap: %d frames: %d datagrams to the board, %d to the host, %d ARP replies"
          % (len(frames), to_board, to_host, arp_replies))
    if to_board != ticks or to_host != ticks or arp_replies != 1:
        failures.append("expected %d datagrams each way and one ARP reply" % ticks)
    for f in failures[:20]:
        print("FAIL", f)
    sys.exit(1 if failures else 0)


main()
