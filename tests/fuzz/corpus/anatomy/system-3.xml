<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Respiratory system</name>
  <name lang="la">Systema respiratorium</name>
  <name lang="sv">Andningsorganen</name>
  <info>The airways and lungs, where oxygen enters the blood and carbon dioxide leaves it.</info>
  <label>
    <id>25</id>
    <caption>Right lung</caption>
    <caption lang="la">Pulmo dexter</caption>
    <caption lang="sv">Höger lunga</caption>
    <info>The larger lung, with three lobes. Its spongy, air-filled tissue appears dark in CT, at about -850 HU.</info>
    <color>#f2a7b8</color>
    <opacity>0.25</opacity>
    <synonym>Pulmo</synonym>
  </label>
  <label>
    <id>26</id>
    <caption>Left lung</caption>
    <caption lang="la">Pulmo sinister</caption>
    <caption lang="sv">Vänster lunga</caption>
    <info>The left lung has two lobes and is a little smaller than the right, because the heart takes up space on the left side.</info>
    <color>#eb9aad</color>
    <opacity>0.25</opacity>
    <synonym>Pulmo</synonym>
  </label>
  <label>
    <id>27</id>
    <caption>Trachea and bronchi</caption>
    <caption lang="la">Trachea et bronchi</caption>
    <caption lang="sv">Luftstrupe och bronker</caption>
    <info>The windpipe, held open by rings of cartilage, divides at the carina into the two main bronchi, which branch further inside the lungs.</info>
    <color>#8fcbe0</color>
    <synonym>Windpipe</synonym>
    <synonym>Luftstrupen</synonym>
    <synonym>Bronchial tree</synonym>
  </label>
</group>
