<?xml version="1.0" encoding="UTF-8"?>
<!-- Fetches VDMCheck2 (the INTO-CPS FMI 2 checker) and its dependencies from Maven Central:
     mvn -q -f tools/vdmcheck/pom.xml dependency:copy-dependencies -DoutputDirectory=../../build/vdmcheck
     (make vdmcheck does it; tests/test_vdmcheck.py runs it from that folder). -->
<project xmlns="http://maven.apache.org/POM/4.0.0">
  <modelVersion>4.0.0</modelVersion>
  <groupId>local.quadrotor-rise</groupId>
  <artifactId>vdmcheck-fetch</artifactId>
  <version>1</version>
  <packaging>pom</packaging>
  <dependencies>
    <dependency>
      <groupId>org.into-cps.vdmcheck.fmi2</groupId>
      <artifactId>vdmcheck2</artifactId>
      <version>1.1.3</version>
    </dependency>
  </dependencies>
</project>
