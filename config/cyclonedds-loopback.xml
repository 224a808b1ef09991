<?xml version="1.0" encoding="UTF-8" ?>
<!-- Vision Graph's shipped Cyclone DDS configuration (docs/design.md section 3).
     Every test, benchmark and the demo use it: traffic stays on the loopback interface,
     no multicast, unicast discovery to 127.0.0.1 only. Domain id comes from the caller.
     A participant lease of 1.5 s, announced every 0.5 s: another process (of any DDS vendor)
     notices a vanished tracker within 2 s, even one that has no writer with a short
     liveliness lease (docs/dds.md, "Other DDS vendors"). Key hashes in outgoing data
     (Internal/GenerateKeyhash): without them Fast DDS ignores the announcement that a Cyclone
     writer was deleted and keeps it matched until the participant's lease runs out. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>64</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <LeaseDuration>1.5 s</LeaseDuration>
      <SPDPInterval>0.5 s</SPDPInterval>
    </Discovery>
    <Internal>
      <GenerateKeyhash>true</GenerateKeyhash>
    </Internal>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
