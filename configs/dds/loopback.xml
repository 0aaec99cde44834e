<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback-only Cyclone DDS configuration: the default of every binary, script and test.
     Interface lo only, multicast off, unicast discovery to 127.0.0.1, room for 100
     participants on this host, and a 3 s participant lease so that a dead worker is noticed
     well inside the 5 s reassignment bound. -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
      <LeaseDuration>3 s</LeaseDuration>
    </Discovery>
    <!-- Key hashes in every sample of a keyed topic, discovery's disposes included: without
         them Fast DDS 2.x does not act on the disposes a process sends as it deletes its
         writers, so a cleanly stopped worker or coordinator stays matched there until its
         lease ends (3.2 s measured) rather than 0.2 s (README "Watching a run"). -->
    <Internal><GenerateKeyhash>true</GenerateKeyhash></Internal>
  </Domain>
</CycloneDDS>
