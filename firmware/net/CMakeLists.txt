# UDP/IPv4 on Ethernet with a static address (ARP, ICMP echo, UDP): the board's network
# stack and the host's end of QEMU's socket. Built for both (no heap, no exceptions).
add_library(tandem_net STATIC src/internet_checksum.cpp src/headers.cpp src/udp_endpoint.cpp)
target_include_directories(tandem_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(tandem_net PRIVATE -fno-exceptions -fno-rtti)
