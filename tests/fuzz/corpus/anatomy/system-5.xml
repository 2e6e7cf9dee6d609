<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Lymphatic system</name>
  <name lang="la">Systema lymphoideum</name>
  <name lang="sv">Lymfsystemet</name>
  <info>Organs of the immune system that filter lymph and blood.</info>
  <label>
    <id>35</id>
    <caption>Spleen</caption>
    <caption lang="la">Splen</caption>
    <caption lang="sv">Mjälte</caption>
    <info>A soft, fist-sized organ under the left lower ribs that filters the blood, removes old red cells and stores immune cells.</info>
    <color>#7d3c98</color>
    <synonym>Lien</synonym>
  </label>
</group>
