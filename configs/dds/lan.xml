<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS over a real network, without multicast: for a coordinator, workers and
     monitors on several machines (README, "Scale out"). Each process says which address is
     its own and where the coordinator's host is, through the environment:

       CGNP_DDS_ADDRESS   this machine's address on the network the run uses
       CGNP_DDS_PEER      the coordinator's host (on the coordinator: its own address)

     Discovery is unicast to that peer, which answers every participant it hears from, so
     workers and monitors need to know only the coordinator's host. Participants announce
     themselves every second and are dropped after a 3 s silence, so a host cut off is
     noticed inside the 5 s reassignment bound and a host back is seen again within ~1 s.
     scripts/hosts.sh uses this file for the hosts it makes as network namespaces. -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface address="${CGNP_DDS_ADDRESS}"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>
      <Peers><Peer address="${CGNP_DDS_PEER}"/></Peers>
      <SPDPInterval>1 s</SPDPInterval>
      <LeaseDuration>3 s</LeaseDuration>
    </Discovery>
    <!-- Key hashes in every sample of a keyed topic, discovery's disposes included: without
         them Fast DDS 2.x does not act on the disposes a process sends as it deletes its
         writers, so a cleanly stopped worker or coordinator stays matched there until its
         lease ends (3.2 s measured) rather than 0.2 s (README "Watching a run"). -->
    <Internal><GenerateKeyhash>true</GenerateKeyhash></Internal>
  </Domain>
</CycloneDDS>
