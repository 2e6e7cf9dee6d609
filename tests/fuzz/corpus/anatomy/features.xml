<?xml version="1.0" encoding="UTF-8"?>
<!-- every optional element once -->
<group>
  <name>Digestive system</name><name lang="la">Systema digestorium</name><info>Organs &amp; glands</info>
  <group><name>Nested</name>
    <label><id>5</id><caption>Liver</caption><caption lang="la">Hepar</caption><info><![CDATA[<b>big</b>]]></info>
      <color>#a0522d</color><opacity>0.8</opacity><synonym>Hepar</synonym><state>ghosted</state></label>
  </group>
  <label><id>7</id><caption> Spleen </caption><color>0.5 0.25 1</color><state>hidden</state></label>
  <label><id>9</id><caption>Kidney</caption><color>200 100 50</color><opacity>0</opacity><state>visible</state></label>
</group>
