<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Skeletal system</name>
  <name lang="la">Systema skeletale</name>
  <name lang="sv">Skelettet</name>
  <info>Bones and cartilage that support the trunk and protect the organs. Bone appears bright in CT: a dense cortex around a spongy interior.</info>
  <group>
    <name>Vertebral column</name>
    <name lang="la">Columna vertebralis</name>
    <name lang="sv">Kotpelaren</name>
    <info>A stack of vertebrae joined by discs that carries the weight of the upper body and encloses the spinal cord.</info>
    <label>
      <id>9</id>
      <caption>Thoracic vertebrae</caption>
      <caption lang="la">Vertebrae thoracicae</caption>
      <caption lang="sv">Bröstkotor</caption>
      <info>The twelve vertebrae of the chest (T1-T12). Each carries a pair of ribs and has a long spinous process that slopes downwards.</info>
      <color>#efe6cf</color>
      <synonym>T1-T12</synonym>
      <synonym>Dorsal vertebrae</synonym>
    </label>
    <label>
      <id>10</id>
      <caption>Lumbar vertebrae</caption>
      <caption lang="la">Vertebrae lumbales</caption>
      <caption lang="sv">Ländkotor</caption>
      <info>The five large vertebrae of the lower back (L1-L5). Their massive bodies carry most of the weight of the trunk.</info>
      <color>#ebdfc2</color>
      <synonym>L1-L5</synonym>
    </label>
    <label>
      <id>11</id>
      <caption>Sacrum and coccyx</caption>
      <caption lang="la">Os sacrum et os coccygis</caption>
      <caption lang="sv">Korsben och svansben</caption>
      <info>Five fused sacral vertebrae form a curved, wedge-shaped bone that joins the spine to the hip bones; the small coccyx (tailbone) hangs below it.</info>
      <color>#e6d7b3</color>
      <synonym>Sacrum</synonym>
      <synonym>Coccyx</synonym>
      <synonym>Tailbone</synonym>
    </label>
    <label>
      <id>12</id>
      <caption>Intervertebral discs</caption>
      <caption lang="la">Disci intervertebrales</caption>
      <caption lang="sv">Mellankotskivor</caption>
      <info>Pads of fibrocartilage with a gel-like core between the vertebral bodies. They absorb shocks and allow the spine to bend.</info>
      <color>#8ec3d9</color>
      <synonym>Spinal discs</synonym>
      <synonym>Diskar</synonym>
    </label>
  </group>
  <group>
    <name>Ribs and sternum</name>
    <name lang="la">Costae et sternum</name>
    <name lang="sv">Revben och bröstben</name>
    <info>Together with the thoracic vertebrae they form the rib cage, which protects the heart and lungs and moves with every breath.</info>
    <label>
      <id>13</id>
      <caption>Right ribs</caption>
      <caption lang="la">Costae dextrae</caption>
      <caption lang="sv">Högra revben</caption>
      <info>The twelve curved ribs of the right side. Ribs 1-7 reach the sternum through their own cartilage, ribs 8-10 through the cartilage above, and ribs 11-12 end freely.</info>
      <color>#f3ead6</color>
      <synonym>Costae</synonym>
    </label>
    <label>
      <id>14</id>
      <caption>Left ribs</caption>
      <caption lang="la">Costae sinistrae</caption>
      <caption lang="sv">Vänstra revben</caption>
      <info>The twelve curved ribs of the left side, each joined at the back to a thoracic vertebra. The lower left ribs shield the spleen and stomach.</info>
      <color>#eee3c9</color>
      <synonym>Costae</synonym>
    </label>
    <label>
      <id>15</id>
      <caption>Costal cartilages</caption>
      <caption lang="la">Cartilagines costales</caption>
      <caption lang="sv">Revbensbrosk</caption>
      <info>Bars of hyaline cartilage that join the front ends of the ribs to the sternum. Their elasticity lets the chest expand; they often calcify with age.</info>
      <color>#a3cde0</color>
      <synonym>Rib cartilages</synonym>
    </label>
    <label>
      <id>16</id>
      <caption>Sternum</caption>
      <caption lang="la">Sternum</caption>
      <caption lang="sv">Bröstben</caption>
      <info>The flat breastbone in the front of the chest, made of the manubrium, the body and the small xiphoid process. It anchors the clavicles and the upper seven pairs of costal cartilages.</info>
      <color>#ecdcbc</color>
      <synonym>Breastbone</synonym>
    </label>
  </group>
  <group>
    <name>Shoulder girdle</name>
    <name lang="la">Cingulum pectorale</name>
    <name lang="sv">Skuldergördeln</name>
    <info>The clavicles and scapulae connect the arms to the trunk.</info>
    <label>
      <id>17</id>
      <caption>Right clavicle</caption>
      <caption lang="la">Clavicula dextra</caption>
      <caption lang="sv">Höger nyckelben</caption>
      <info>An S-shaped bone between the sternum and the shoulder blade that holds the shoulder away from the chest. It is one of the most frequently broken bones.</info>
      <color>#f0e4c8</color>
      <synonym>Collarbone</synonym>
    </label>
    <label>
      <id>18</id>
      <caption>Left clavicle</caption>
      <caption lang="la">Clavicula sinistra</caption>
      <caption lang="sv">Vänster nyckelben</caption>
      <info>The left collarbone, a strut that lies just under the skin above the first rib and can be felt along its whole length.</info>
      <color>#ebdcba</color>
      <synonym>Collarbone</synonym>
    </label>
    <label>
      <id>19</id>
      <caption>Right scapula</caption>
      <caption lang="la">Scapula dextra</caption>
      <caption lang="sv">Höger skulderblad</caption>
      <info>A flat triangular bone on the back of the rib cage. Its socket forms the shoulder joint, and muscles attached to it move the arm.</info>
      <color>#e9ddc0</color>
      <synonym>Shoulder blade</synonym>
    </label>
    <label>
      <id>20</id>
      <caption>Left scapula</caption>
      <caption lang="la">Scapula sinistra</caption>
      <caption lang="sv">Vänster skulderblad</caption>
      <info>The left shoulder blade. It glides over the ribs when the arm is raised; its spine ends in the acromion at the tip of the shoulder.</info>
      <color>#e4d5b2</color>
      <synonym>Shoulder blade</synonym>
    </label>
  </group>
  <group>
    <name>Pelvis</name>
    <name lang="la">Pelvis</name>
    <name lang="sv">Bäckenet</name>
    <info>The bony ring of the two hip bones and the sacrum that carries the trunk and protects the pelvic organs.</info>
    <label>
      <id>21</id>
      <caption>Right hip bone</caption>
      <caption lang="la">Os coxae dextrum</caption>
      <caption lang="sv">Höger höftben</caption>
      <info>Formed by the fused ilium, ischium and pubis. The wide iliac wing supports the abdomen and the cup-shaped acetabulum holds the head of the thigh bone.</info>
      <color>#e8d9b5</color>
      <synonym>Innominate bone</synonym>
      <synonym>Ilium</synonym>
    </label>
    <label>
      <id>22</id>
      <caption>Left hip bone</caption>
      <caption lang="la">Os coxae sinistrum</caption>
      <caption lang="sv">Vänster höftben</caption>
      <info>The left hip bone. The two hip bones meet in front at the pubic symphysis and join the sacrum behind at the sacroiliac joints.</info>
      <color>#e2d1a8</color>
      <synonym>Innominate bone</synonym>
      <synonym>Ilium</synonym>
    </label>
  </group>
  <group>
    <name>Lower limb</name>
    <name lang="la">Membrum inferius</name>
    <name lang="sv">Nedre extremiteten</name>
    <info>Only the upper ends of the thigh bones lie inside the phantom.</info>
    <label>
      <id>23</id>
      <caption>Right femur</caption>
      <caption lang="la">Femur dextrum</caption>
      <caption lang="sv">Höger lårben</caption>
      <info>The thigh bone, the longest and strongest bone of the body. Its round head sits in the acetabulum and forms the hip joint.</info>
      <color>#efe3c7</color>
      <synonym>Thigh bone</synonym>
      <synonym>Os femoris</synonym>
    </label>
    <label>
      <id>24</id>
      <caption>Left femur</caption>
      <caption lang="la">Femur sinistrum</caption>
      <caption lang="sv">Vänster lårben</caption>
      <info>The left thigh bone. The greater trochanter, the bump on the side of the hip, is an attachment for the gluteal muscles.</info>
      <color>#e9dbb9</color>
      <synonym>Thigh bone</synonym>
      <synonym>Os femoris</synonym>
    </label>
  </group>
</group>
