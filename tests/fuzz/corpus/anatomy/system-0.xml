<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Integumentary system</name>
  <name lang="la">Integumentum commune</name>
  <name lang="sv">Hudsystemet</name>
  <info>The body's outer covering: skin and the fatty layer beneath it.</info>
  <label>
    <id>1</id>
    <caption>Skin</caption>
    <caption lang="la">Cutis</caption>
    <caption lang="sv">Hud</caption>
    <info>The largest organ of the body, a 1-4 mm layer of epidermis and dermis that protects against injury, infection and water loss.</info>
    <color>#f1c27d</color>
    <opacity>0.15</opacity>
    <synonym>Integument</synonym>
    <synonym>Cutis</synonym>
    <state>ghosted</state>
  </label>
  <label>
    <id>2</id>
    <caption>Subcutaneous fat</caption>
    <caption lang="la">Tela subcutanea</caption>
    <caption lang="sv">Underhudsfett</caption>
    <info>Fatty tissue between the skin and the muscles that stores energy and insulates the body. It is thickest over the abdomen and buttocks and appears at about -100 HU in CT.</info>
    <color>#f7e08f</color>
    <opacity>0.1</opacity>
    <synonym>Hypodermis</synonym>
    <synonym>Subcutis</synonym>
    <state>hidden</state>
  </label>
</group>
