<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Muscular system</name>
  <name lang="la">Systema musculare</name>
  <name lang="sv">Muskelsystemet</name>
  <info>Skeletal muscles of the trunk wall that move and stabilise the body and take part in breathing.</info>
  <label>
    <id>3</id>
    <caption>Chest wall muscles</caption>
    <caption lang="la">Musculi thoracis</caption>
    <caption lang="sv">Bröstkorgens muskler</caption>
    <info>The pectoral, intercostal and shoulder muscles that cover the rib cage. The intercostal muscles between the ribs lift and lower the ribs during breathing.</info>
    <color>#c1443c</color>
    <opacity>0.4</opacity>
    <synonym>Pectoral muscles</synonym>
    <synonym>Intercostal muscles</synonym>
    <state>ghosted</state>
  </label>
  <label>
    <id>4</id>
    <caption>Abdominal wall muscles</caption>
    <caption lang="la">Musculi abdominis</caption>
    <caption lang="sv">Bukväggens muskler</caption>
    <info>The rectus abdominis, the oblique muscles and the transversus abdominis form the front and sides of the abdomen. They protect the abdominal organs and flex and twist the trunk.</info>
    <color>#b83b3b</color>
    <opacity>0.4</opacity>
    <synonym>Rectus abdominis</synonym>
    <synonym>Oblique muscles</synonym>
    <state>ghosted</state>
  </label>
  <label>
    <id>5</id>
    <caption>Back muscles</caption>
    <caption lang="la">Musculi dorsi</caption>
    <caption lang="sv">Ryggmuskler</caption>
    <info>The deep back muscles, mainly the erector spinae, run in two columns beside the spinous processes. They keep the spine upright and extend it.</info>
    <color>#a63a32</color>
    <opacity>0.4</opacity>
    <synonym>Erector spinae</synonym>
    <synonym>Musculus erector spinae</synonym>
  </label>
  <label>
    <id>6</id>
    <caption>Gluteal muscles</caption>
    <caption lang="la">Musculi glutei</caption>
    <caption lang="sv">Sätesmuskler</caption>
    <info>The gluteus maximus, medius and minimus form the buttocks. They extend and abduct the hip and keep the pelvis level when walking.</info>
    <color>#b5473f</color>
    <opacity>0.4</opacity>
    <synonym>Gluteus maximus</synonym>
    <synonym>Buttock muscles</synonym>
  </label>
  <label>
    <id>7</id>
    <caption>Psoas major</caption>
    <caption lang="la">Musculus psoas major</caption>
    <caption lang="sv">Stora ländmuskeln</caption>
    <info>A long muscle on each side of the lumbar spine that runs over the pelvic brim to the thigh bone. It is the strongest flexor of the hip.</info>
    <color>#cc5a48</color>
    <synonym>Psoas</synonym>
    <synonym>Iliopsoas</synonym>
  </label>
  <label>
    <id>8</id>
    <caption>Diaphragm</caption>
    <caption lang="la">Diaphragma</caption>
    <caption lang="sv">Diafragma</caption>
    <info>A dome-shaped sheet of muscle that separates the chest from the abdomen. It is the main muscle of breathing: when it contracts the domes flatten and air flows into the lungs.</info>
    <color>#d46a4c</color>
    <synonym>Mellangärdet</synonym>
    <synonym>Thoracic diaphragm</synonym>
    <state>ghosted</state>
  </label>
</group>
