<?xml version="1.0" encoding="UTF-8"?>
<!-- Anatomy description of the embedded torso phantom (feature D3), read by src/core/phantom/Phantom.cpp
     (embedded at build time). Label ids are the raw values of the phantom's label map. Text without
     lang is English; la is the Latin name after Terminologia Anatomica (TA2), sv Swedish, de German.
     Format: docs/ANATOMY_FORMAT.md. -->
<group>
  <name>Torso phantom</name>
  <name lang="la">Truncus</name>
  <name lang="sv">Bålfantom</name>
  <name lang="de">Rumpfphantom</name>
  <info>A procedural adult torso from the pelvis to the base of the neck, with CT-like Hounsfield values. It is the default data set and needs no download; select a structure to read where it lies, what it does, how it looks on CT and why it matters.</info>

  <group>
    <name>Integumentary system</name>
    <name lang="la">Integumentum commune</name>
    <name lang="sv">Hudsystemet</name>
    <name lang="de">Hautsystem</name>
    <info>The body's outer covering: the skin and the fatty layer beneath it. On CT the skin is a thin bright line and the subcutaneous fat a dark layer at about -100 HU.</info>
    <role>context</role>
    <label>
      <id>1</id>
      <caption>Skin</caption>
      <caption lang="la">Cutis</caption>
      <caption lang="sv">Hud</caption>
      <caption lang="de">Haut</caption>
      <info>The largest organ of the body, a 1-4 mm layer of epidermis and dermis covering the whole trunk. It protects against injury, infection and water loss and helps to control body temperature. On CT it is a thin soft-tissue line (about 30-50 HU) outside the darker subcutaneous fat. Pressure ulcers form where the skin is squeezed between bone and the bed, for example over the sacrum.</info>
      <color>#f1c27d</color>
      <opacity>0.15</opacity>
      <synonym>Integument</synonym>
      <synonym>Cutis</synonym>
      <synonym lang="sv">Huden</synonym>
      <synonym lang="sv">Kutis</synonym>
      <synonym lang="de">Kutis</synonym>
      <synonym lang="de">Integument</synonym>
      <state>ghosted</state>
    </label>
    <label>
      <id>2</id>
      <caption>Subcutaneous fat</caption>
      <caption lang="la">Tela subcutanea</caption>
      <caption lang="sv">Underhudsfett</caption>
      <caption lang="de">Unterhautfettgewebe</caption>
      <info>Fatty tissue between the skin and the muscles that stores energy, insulates the body and cushions it. It is thickest over the abdomen and buttocks, and its thickness varies more between people than any other tissue. On CT it appears dark grey at about -100 HU. Subcutaneous fat is measured on CT together with the visceral fat inside the abdomen, which is the part linked to diabetes and heart disease.</info>
      <color>#f7e08f</color>
      <opacity>0.1</opacity>
      <synonym>Hypodermis</synonym>
      <synonym>Subcutis</synonym>
      <synonym lang="sv">Subkutant fett</synonym>
      <synonym lang="sv">Subkutis</synonym>
      <synonym lang="de">Subkutis</synonym>
      <synonym lang="de">Hypodermis</synonym>
      <state>hidden</state>
    </label>
  </group>

  <group>
    <name>Muscular system</name>
    <name lang="la">Systema musculare</name>
    <name lang="sv">Muskelsystemet</name>
    <name lang="de">Muskelsystem</name>
    <info>Skeletal muscles of the trunk wall that move and stabilise the body and take part in breathing. Muscle has soft-tissue density on CT (about 40-60 HU), lower where fat has grown into it.</info>
    <role>context</role>
    <label>
      <id>3</id>
      <caption>Chest wall muscles</caption>
      <caption lang="la">Musculi thoracis</caption>
      <caption lang="sv">Bröstkorgens muskler</caption>
      <caption lang="de">Brustwandmuskulatur</caption>
      <info>The pectoral, intercostal and shoulder muscles that cover the rib cage. The intercostal muscles between the ribs lift and lower the ribs during breathing, and the pectoral muscles move the arms. On CT they are soft tissue (about 40-60 HU) between the subcutaneous fat and the ribs. Breast implants lie in front of or behind the pectoralis major and are seen clearly on chest CT.</info>
      <color>#c1443c</color>
      <opacity>0.4</opacity>
      <synonym>Pectoral muscles</synonym>
      <synonym>Intercostal muscles</synonym>
      <synonym lang="sv">Bröstmuskler</synonym>
      <synonym lang="sv">Interkostalmuskler</synonym>
      <synonym lang="de">Brustmuskeln</synonym>
      <synonym lang="de">Zwischenrippenmuskeln</synonym>
      <state>ghosted</state>
    </label>
    <label>
      <id>4</id>
      <caption>Abdominal wall muscles</caption>
      <caption lang="la">Musculi abdominis</caption>
      <caption lang="sv">Bukväggens muskler</caption>
      <caption lang="de">Bauchwandmuskulatur</caption>
      <info>The rectus abdominis, the external and internal oblique muscles and the transversus abdominis form the front and sides of the abdominal wall. They protect the abdominal organs, flex and twist the trunk and raise the pressure in the abdomen for coughing and straining. On CT they are thin layers of muscle separated by fat planes, joined in the midline by the linea alba. Weak points of the wall, such as the umbilicus and the inguinal canal, are where hernias form.</info>
      <color>#b83b3b</color>
      <opacity>0.4</opacity>
      <synonym>Rectus abdominis</synonym>
      <synonym>Oblique muscles</synonym>
      <synonym lang="sv">Raka bukmuskeln</synonym>
      <synonym lang="sv">Sneda bukmuskler</synonym>
      <synonym lang="de">Gerader Bauchmuskel</synonym>
      <synonym lang="de">Schräge Bauchmuskeln</synonym>
      <state>ghosted</state>
    </label>
    <label>
      <id>5</id>
      <caption>Back muscles</caption>
      <caption lang="la">Musculi dorsi</caption>
      <caption lang="sv">Ryggmuskler</caption>
      <caption lang="de">Rückenmuskulatur</caption>
      <info>The deep back muscles, mainly the erector spinae, run in two columns beside the spinous processes from the sacrum to the neck. They keep the spine upright and extend it. On CT they form large soft-tissue masses behind the transverse processes, into which fat grows with age and disuse. Strain of these muscles is the most common cause of acute low back pain.</info>
      <color>#a63a32</color>
      <opacity>0.4</opacity>
      <synonym>Erector spinae</synonym>
      <synonym>Deep back muscles</synonym>
      <synonym lang="sv">Erector spinae</synonym>
      <synonym lang="sv">Djupa ryggmuskler</synonym>
      <synonym lang="de">Erector spinae</synonym>
      <synonym lang="de">Tiefe Rückenmuskeln</synonym>
    </label>
    <label>
      <id>6</id>
      <caption>Gluteal muscles</caption>
      <caption lang="la">Musculi glutei</caption>
      <caption lang="sv">Sätesmuskler</caption>
      <caption lang="de">Gesäßmuskulatur</caption>
      <info>The gluteus maximus, medius and minimus form the buttocks, layered from the surface inwards over the back of the pelvis. They extend and abduct the hip and keep the pelvis level when walking. On CT the large gluteus maximus lies directly under the subcutaneous fat behind the hip bones. Intramuscular injections go into the upper outer quadrant of the buttock to avoid the sciatic nerve beneath these muscles.</info>
      <color>#b5473f</color>
      <opacity>0.4</opacity>
      <synonym>Gluteus maximus</synonym>
      <synonym>Buttock muscles</synonym>
      <synonym lang="sv">Gluteus maximus</synonym>
      <synonym lang="sv">Sätesmusklerna</synonym>
      <synonym lang="de">Gluteus maximus</synonym>
      <synonym lang="de">Gesäßmuskeln</synonym>
    </label>
    <label>
      <id>7</id>
      <caption>Psoas major</caption>
      <caption lang="la">Musculus psoas major</caption>
      <caption lang="sv">Stora ländmuskeln</caption>
      <caption lang="de">Großer Lendenmuskel</caption>
      <info>A long muscle on each side of the lumbar spine, arising from T12-L4, that runs over the pelvic brim to the lesser trochanter of the thigh bone. It is the strongest flexor of the hip. On CT it is a round soft-tissue column beside the vertebral bodies that widens downwards, with the ureter lying on its front. A psoas abscess, from a spinal infection or Crohn disease, spreads along the muscle and can reach the groin.</info>
      <color>#cc5a48</color>
      <synonym>Psoas</synonym>
      <synonym>Iliopsoas</synonym>
      <synonym lang="sv">Psoas</synonym>
      <synonym lang="sv">Iliopsoas</synonym>
      <synonym lang="de">Psoas</synonym>
      <synonym lang="de">Iliopsoas</synonym>
    </label>
    <label>
      <id>8</id>
      <caption>Diaphragm</caption>
      <caption lang="la">Diaphragma</caption>
      <caption lang="sv">Diafragma</caption>
      <caption lang="de">Zwerchfell</caption>
      <info>A dome-shaped sheet of muscle that separates the chest from the abdomen, higher on the right above the liver than on the left. It is the main muscle of breathing: when it contracts the domes flatten and air flows into the lungs. On CT it is a thin soft-tissue band that is visible mainly where fat or air lies on both sides of it. Abdominal organs can herniate through its oesophageal hiatus (hiatal hernia) or, after trauma, through a tear.</info>
      <color>#d46a4c</color>
      <synonym>Thoracic diaphragm</synonym>
      <synonym lang="sv">Mellangärdet</synonym>
      <synonym lang="sv">Diafragman</synonym>
      <synonym lang="de">Diaphragma</synonym>
      <synonym lang="de">Zwerchfellmuskel</synonym>
      <state>ghosted</state>
    </label>
  </group>

  <group>
    <name>Skeletal system</name>
    <name lang="la">Systema skeletale</name>
    <name lang="sv">Skelettet</name>
    <name lang="de">Skelettsystem</name>
    <info>Bones and cartilage that support the trunk and protect the organs. Bone appears bright in CT: a dense cortex (above 700 HU) around a spongy interior.</info>
    <role>context</role>
    <group>
      <name>Vertebral column</name>
      <name lang="la">Columna vertebralis</name>
      <name lang="sv">Kotpelaren</name>
      <name lang="de">Wirbelsäule</name>
      <info>A stack of vertebrae joined by discs that carries the weight of the upper body and encloses the spinal cord. It has a forward curve in the neck and lower back and a backward curve in the chest.</info>
      <label>
        <id>9</id>
        <caption>Thoracic vertebrae</caption>
        <caption lang="la">Vertebrae thoracicae</caption>
        <caption lang="sv">Bröstkotor</caption>
        <caption lang="de">Brustwirbel</caption>
        <info>The twelve vertebrae of the chest (T1-T12). Each carries a pair of ribs and has a long spinous process that slopes downwards, and together they give the back its gentle backward curve (kyphosis). On CT their heart-shaped bodies show a bright cortex around spongy bone, and the costovertebral joints are seen on both sides. Osteoporotic wedge fractures are most common in the middle and lower thoracic vertebrae.</info>
        <color>#efe6cf</color>
        <synonym>T1-T12</synonym>
        <synonym>Dorsal vertebrae</synonym>
        <synonym lang="sv">T1-T12</synonym>
        <synonym lang="sv">Torakalkotor</synonym>
        <synonym lang="de">T1-T12</synonym>
        <synonym lang="de">Thorakalwirbel</synonym>
      </label>
      <label>
        <id>10</id>
        <caption>Lumbar vertebrae</caption>
        <caption lang="la">Vertebrae lumbales</caption>
        <caption lang="sv">Ländkotor</caption>
        <caption lang="de">Lendenwirbel</caption>
        <info>The five large vertebrae of the lower back (L1-L5), which form the forward curve of the lumbar spine (lordosis). Their massive bodies carry most of the weight of the trunk, and the spinal cord ends behind L1-L2. On CT their bodies and the facet joints are seen clearly in a bone window. Most disc herniations occur at L4-L5 and L5-S1 and press on the nerve roots to the legs (sciatica).</info>
        <color>#ebdfc2</color>
        <synonym>L1-L5</synonym>
        <synonym lang="sv">L1-L5</synonym>
        <synonym lang="sv">Lumbalkotor</synonym>
        <synonym lang="de">L1-L5</synonym>
        <synonym lang="de">Lumbalwirbel</synonym>
      </label>
      <label>
        <id>11</id>
        <caption>Sacrum and coccyx</caption>
        <caption lang="la">Os sacrum et os coccygis</caption>
        <caption lang="sv">Korsben och svansben</caption>
        <caption lang="de">Kreuzbein und Steißbein</caption>
        <info>Five fused sacral vertebrae form a curved, wedge-shaped bone that joins the spine to the hip bones at the sacroiliac joints; the small coccyx (tailbone) hangs below it. The sacral nerve roots leave through its foramina to the pelvic organs and legs. On CT the sacroiliac joints are examined for erosions and sclerosis in inflammatory back pain. Insufficiency fractures of the sacrum in elderly people are often missed on radiographs but visible on CT.</info>
        <color>#e6d7b3</color>
        <synonym>Sacrum</synonym>
        <synonym>Coccyx</synonym>
        <synonym>Tailbone</synonym>
        <synonym lang="sv">Korsbenet</synonym>
        <synonym lang="sv">Svansbenet</synonym>
        <synonym lang="de">Os sacrum</synonym>
        <synonym lang="de">Steißbein</synonym>
        <synonym lang="de">Os coccygis</synonym>
      </label>
      <label>
        <id>12</id>
        <caption>Intervertebral discs</caption>
        <caption lang="la">Disci intervertebrales</caption>
        <caption lang="sv">Mellankotskivor</caption>
        <caption lang="de">Bandscheiben</caption>
        <info>Pads of fibrocartilage with a gel-like core (nucleus pulposus) between the vertebral bodies. They absorb shocks and allow the spine to bend. On CT they have soft-tissue density (about 70-100 HU), darker than the vertebral bodies, and gas or calcification in them is a sign of degeneration. When the core bulges through a tear in the outer ring (disc herniation) it can compress a nerve root.</info>
        <color>#8ec3d9</color>
        <synonym>Spinal discs</synonym>
        <synonym lang="sv">Diskar</synonym>
        <synonym lang="sv">Diskus</synonym>
        <synonym lang="de">Zwischenwirbelscheiben</synonym>
        <synonym lang="de">Disci intervertebrales</synonym>
      </label>
    </group>
    <group>
      <name>Ribs and sternum</name>
      <name lang="la">Costae et sternum</name>
      <name lang="sv">Revben och bröstben</name>
      <name lang="de">Rippen und Brustbein</name>
      <info>Together with the thoracic vertebrae they form the rib cage, which protects the heart and lungs and moves with every breath. Rib fractures are the most common injury of the chest.</info>
      <label>
        <id>13</id>
        <caption>Right ribs</caption>
        <caption lang="la">Costae dextrae</caption>
        <caption lang="sv">Högra revben</caption>
        <caption lang="de">Rechte Rippen</caption>
        <info>The twelve curved ribs of the right side, each joined at the back to a thoracic vertebra. Ribs 1-7 reach the sternum through their own cartilage, ribs 8-10 through the cartilage above, and ribs 11-12 end freely. On CT each rib is followed through many axial images, and 3D reconstructions help to count them. Fractures of the lower right ribs can go with injuries of the liver and the right kidney.</info>
        <color>#f3ead6</color>
        <synonym>Costae (right)</synonym>
        <synonym lang="sv">Revbenen (höger)</synonym>
        <synonym lang="de">Rippen (rechts)</synonym>
      </label>
      <label>
        <id>14</id>
        <caption>Left ribs</caption>
        <caption lang="la">Costae sinistrae</caption>
        <caption lang="sv">Vänstra revben</caption>
        <caption lang="de">Linke Rippen</caption>
        <info>The twelve curved ribs of the left side, each joined at the back to a thoracic vertebra, which with the sternum enclose the heart and left lung. The lower left ribs shield the spleen and stomach. On CT their bright cortex curves around the chest wall outside the pleura. Fractures of the lower left ribs should raise suspicion of an injury to the spleen.</info>
        <color>#eee3c9</color>
        <synonym>Costae (left)</synonym>
        <synonym lang="sv">Revbenen (vänster)</synonym>
        <synonym lang="de">Rippen (links)</synonym>
      </label>
      <label>
        <id>15</id>
        <caption>Costal cartilages</caption>
        <caption lang="la">Cartilagines costales</caption>
        <caption lang="sv">Revbensbrosk</caption>
        <caption lang="de">Rippenknorpel</caption>
        <info>Bars of hyaline cartilage that join the front ends of the ribs to the sternum. Their elasticity lets the chest expand with each breath. On CT uncalcified cartilage has soft-tissue density (about 100 HU), and with age it calcifies in rings and patches. Inflammation where they meet the sternum (costochondritis) is a common, harmless cause of chest pain.</info>
        <color>#a3cde0</color>
        <synonym>Rib cartilages</synonym>
        <synonym lang="sv">Kostalbrosk</synonym>
        <synonym lang="de">Kostalknorpel</synonym>
      </label>
      <label>
        <id>16</id>
        <caption>Sternum</caption>
        <caption lang="la">Sternum</caption>
        <caption lang="sv">Bröstben</caption>
        <caption lang="de">Brustbein</caption>
        <info>The flat breastbone in the front of the chest, made of the manubrium, the body and the small xiphoid process. It anchors the clavicles and the upper seven pairs of costal cartilages and protects the heart behind it. On CT it shows a thin cortex around marrow, and the sternal angle between manubrium and body lies at the level of the second ribs. Heart surgery is usually done through a cut along its length (median sternotomy).</info>
        <color>#ecdcbc</color>
        <synonym>Breastbone</synonym>
        <synonym lang="sv">Sternum</synonym>
        <synonym lang="sv">Bröstbenet</synonym>
        <synonym lang="de">Sternum</synonym>
      </label>
    </group>
    <group>
      <name>Shoulder girdle</name>
      <name lang="la">Cingulum pectorale</name>
      <name lang="sv">Skuldergördeln</name>
      <name lang="de">Schultergürtel</name>
      <info>The clavicles and scapulae connect the arms to the trunk; only the sternoclavicular joint joins them to the axial skeleton, so the shoulders are very mobile.</info>
      <label>
        <id>17</id>
        <caption>Right clavicle</caption>
        <caption lang="la">Clavicula dextra</caption>
        <caption lang="sv">Höger nyckelben</caption>
        <caption lang="de">Rechtes Schlüsselbein</caption>
        <info>An S-shaped bone between the sternum and the acromion of the right shoulder blade that holds the shoulder away from the chest. The subclavian vessels and the brachial plexus pass beneath it to the arm. On CT it lies just under the skin in front of the first rib. It is one of the most frequently broken bones, usually in its middle third.</info>
        <color>#f0e4c8</color>
        <synonym>Collarbone (right)</synonym>
        <synonym lang="sv">Nyckelbenet (höger)</synonym>
        <synonym lang="de">Klavikula (rechts)</synonym>
      </label>
      <label>
        <id>18</id>
        <caption>Left clavicle</caption>
        <caption lang="la">Clavicula sinistra</caption>
        <caption lang="sv">Vänster nyckelben</caption>
        <caption lang="de">Linkes Schlüsselbein</caption>
        <info>The left collarbone, a strut that lies just under the skin above the first rib and can be felt along its whole length. It transmits forces from the arm to the trunk through the sternoclavicular joint. On CT its medial end is checked for dislocation, which can press on the great vessels behind it. Its medial growth plate is among the last in the body to close, in the mid-twenties.</info>
        <color>#ebdcba</color>
        <synonym>Collarbone (left)</synonym>
        <synonym lang="sv">Nyckelbenet (vänster)</synonym>
        <synonym lang="de">Klavikula (links)</synonym>
      </label>
      <label>
        <id>19</id>
        <caption>Right scapula</caption>
        <caption lang="la">Scapula dextra</caption>
        <caption lang="sv">Höger skulderblad</caption>
        <caption lang="de">Rechtes Schulterblatt</caption>
        <info>A flat triangular bone on the back of the right side of the rib cage, over the second to seventh ribs. Its socket (glenoid) forms the shoulder joint, and the muscles attached to it move and steady the arm. On CT its thin blade and the glenoid are seen well in a bone window. Paralysis of the serratus anterior makes it stand out from the back (winged scapula).</info>
        <color>#e9ddc0</color>
        <synonym>Shoulder blade (right)</synonym>
        <synonym lang="sv">Skulderbladet (höger)</synonym>
        <synonym lang="de">Skapula (rechts)</synonym>
      </label>
      <label>
        <id>20</id>
        <caption>Left scapula</caption>
        <caption lang="la">Scapula sinistra</caption>
        <caption lang="sv">Vänster skulderblad</caption>
        <caption lang="de">Linkes Schulterblatt</caption>
        <info>The left shoulder blade. It glides over the ribs when the arm is raised; its spine ends in the acromion at the tip of the shoulder, and the coracoid process points forwards below the clavicle. On CT it lies behind the rib cage, separated from it by the serratus anterior and subscapularis muscles. Fractures of the scapula need high-energy trauma and often go with rib fractures.</info>
        <color>#e4d5b2</color>
        <synonym>Shoulder blade (left)</synonym>
        <synonym lang="sv">Skulderbladet (vänster)</synonym>
        <synonym lang="de">Skapula (links)</synonym>
      </label>
    </group>
    <group>
      <name>Pelvis</name>
      <name lang="la">Pelvis</name>
      <name lang="sv">Bäckenet</name>
      <name lang="de">Becken</name>
      <info>The bony ring of the two hip bones and the sacrum that carries the trunk onto the legs and protects the pelvic organs. A break in the ring in one place usually goes with a second injury elsewhere in it.</info>
      <label>
        <id>21</id>
        <caption>Right hip bone</caption>
        <caption lang="la">Os coxae dextrum</caption>
        <caption lang="sv">Höger höftben</caption>
        <caption lang="de">Rechtes Hüftbein</caption>
        <info>Formed by the fused ilium, ischium and pubis. The wide iliac wing supports the abdomen, and the cup-shaped acetabulum holds the head of the right thigh bone. On CT the thick bone around the acetabulum is assessed in 3D reconstructions after trauma. The posterior iliac crest, rich in red marrow, is the usual site of bone marrow biopsy.</info>
        <color>#e8d9b5</color>
        <synonym>Innominate bone (right)</synonym>
        <synonym>Ilium (right)</synonym>
        <synonym lang="sv">Bäckenbenet (höger)</synonym>
        <synonym lang="de">Os coxae (rechts)</synonym>
        <synonym lang="de">Beckenknochen (rechts)</synonym>
      </label>
      <label>
        <id>22</id>
        <caption>Left hip bone</caption>
        <caption lang="la">Os coxae sinistrum</caption>
        <caption lang="sv">Vänster höftben</caption>
        <caption lang="de">Linkes Hüftbein</caption>
        <info>The left hip bone. The two hip bones meet in front at the pubic symphysis and join the sacrum behind at the sacroiliac joints, closing the pelvic ring. On CT the obturator foramen, the large opening between pubis and ischium, is seen in the lower part of the bone. Because the pelvis is a ring, a fracture in one place usually goes with a second injury elsewhere in it.</info>
        <color>#e2d1a8</color>
        <synonym>Innominate bone (left)</synonym>
        <synonym>Ilium (left)</synonym>
        <synonym lang="sv">Bäckenbenet (vänster)</synonym>
        <synonym lang="de">Os coxae (links)</synonym>
        <synonym lang="de">Beckenknochen (links)</synonym>
      </label>
    </group>
    <group>
      <name>Lower limb</name>
      <name lang="la">Membrum inferius</name>
      <name lang="sv">Nedre extremiteten</name>
      <name lang="de">Untere Extremität</name>
      <info>Only the upper ends of the thigh bones lie inside the phantom, with the hip joints where they meet the pelvis.</info>
      <label>
        <id>23</id>
        <caption>Right femur</caption>
        <caption lang="la">Femur dextrum</caption>
        <caption lang="sv">Höger lårben</caption>
        <caption lang="de">Rechter Oberschenkelknochen</caption>
        <info>The right thigh bone, the longest and strongest bone of the body. Its round head sits in the acetabulum and forms the hip joint; the neck joins the shaft at about 125 degrees. On CT only its upper end lies in the phantom, with spongy bone in the head and neck and a dense cortex in the shaft. Fractures of the femoral neck are common in elderly people and can cut off the blood supply to the head.</info>
        <color>#efe3c7</color>
        <synonym>Thigh bone (right)</synonym>
        <synonym>Os femoris (right)</synonym>
        <synonym lang="sv">Lårbenet (höger)</synonym>
        <synonym lang="de">Femur (rechts)</synonym>
        <synonym lang="de">Os femoris (rechts)</synonym>
      </label>
      <label>
        <id>24</id>
        <caption>Left femur</caption>
        <caption lang="la">Femur sinistrum</caption>
        <caption lang="sv">Vänster lårben</caption>
        <caption lang="de">Linker Oberschenkelknochen</caption>
        <info>The left thigh bone. The greater trochanter, the bump on the side of the hip, is an attachment for the gluteal muscles, and the lesser trochanter for the iliopsoas. On CT the density of the femoral neck can be measured to assess osteoporosis. Intertrochanteric fractures after falls are fixed surgically so that the patient can walk again soon.</info>
        <color>#e9dbb9</color>
        <synonym>Thigh bone (left)</synonym>
        <synonym>Os femoris (left)</synonym>
        <synonym lang="sv">Lårbenet (vänster)</synonym>
        <synonym lang="de">Femur (links)</synonym>
        <synonym lang="de">Os femoris (links)</synonym>
      </label>
    </group>
  </group>

  <group>
    <name>Respiratory system</name>
    <name lang="la">Systema respiratorium</name>
    <name lang="sv">Andningsorganen</name>
    <name lang="de">Atmungssystem</name>
    <info>The airways and lungs, where oxygen enters the blood and carbon dioxide leaves it. Air-filled lung is very dark on CT (about -850 HU) and is read in a lung window.</info>
    <role>focus</role>
    <label>
      <id>25</id>
      <caption>Right lung</caption>
      <caption lang="la">Pulmo dexter</caption>
      <caption lang="sv">Höger lunga</caption>
      <caption lang="de">Rechter Lungenflügel</caption>
      <info>The larger lung, with three lobes separated by the oblique and horizontal fissures, resting on the right dome of the diaphragm. It exchanges oxygen and carbon dioxide across about half of the body's alveolar surface. Its spongy, air-filled tissue appears dark in CT, at about -850 HU, and is read in a lung window. The right main bronchus is wider and more vertical than the left, so inhaled objects and aspiration pneumonia are more common on the right.</info>
      <color>#f2a7b8</color>
      <opacity>0.25</opacity>
      <synonym>Pulmo (right)</synonym>
      <synonym lang="sv">Högra lungan</synonym>
      <synonym lang="de">Rechte Lunge</synonym>
    </label>
    <label>
      <id>26</id>
      <caption>Left lung</caption>
      <caption lang="la">Pulmo sinister</caption>
      <caption lang="sv">Vänster lunga</caption>
      <caption lang="de">Linker Lungenflügel</caption>
      <info>The left lung has two lobes and is a little smaller than the right, because the heart takes up space on the left side; its upper lobe has a tongue-shaped lingula beside the heart. It lies in its own pleural cavity, separate from the right lung. On CT it is dark aerated tissue (about -850 HU) with bright branching vessels. Air in the pleural space (pneumothorax) collapses the lung and shows on CT as black space without vessels around it.</info>
      <color>#eb9aad</color>
      <opacity>0.25</opacity>
      <synonym>Pulmo (left)</synonym>
      <synonym lang="sv">Vänstra lungan</synonym>
      <synonym lang="de">Linke Lunge</synonym>
    </label>
    <label>
      <id>27</id>
      <caption>Trachea and bronchi</caption>
      <caption lang="la">Trachea et bronchi</caption>
      <caption lang="sv">Luftstrupe och bronker</caption>
      <caption lang="de">Luftröhre und Bronchien</caption>
      <info>The windpipe, held open by rings of cartilage, runs from the larynx through the neck and upper chest and divides at the carina (about T4-T5) into the two main bronchi, which branch further inside the lungs. It conducts air to and from the lungs and is lined with mucus and cilia that sweep out dust. On CT its lumen is air (about -1000 HU). Inhaled foreign bodies more often enter the right main bronchus, which is wider and steeper.</info>
      <color>#8fcbe0</color>
      <synonym>Windpipe</synonym>
      <synonym>Bronchial tree</synonym>
      <synonym lang="sv">Luftstrupen</synonym>
      <synonym lang="sv">Bronkerna</synonym>
      <synonym lang="de">Trachea</synonym>
      <synonym lang="de">Bronchialbaum</synonym>
    </label>
  </group>

  <group>
    <name>Circulatory system</name>
    <name lang="la">Systema cardiovasculare</name>
    <name lang="sv">Cirkulationssystemet</name>
    <name lang="de">Herz-Kreislauf-System</name>
    <info>The heart and the great vessels. The phantom shows the blood with intravenous contrast, so the vessels are brighter than the organs, as in a real contrast CT.</info>
    <role>focus</role>
    <label>
      <id>28</id>
      <caption>Heart</caption>
      <caption lang="la">Cor</caption>
      <caption lang="sv">Hjärta</caption>
      <caption lang="de">Herz</caption>
      <info>A muscular pump of four chambers that lies behind the sternum with its apex pointing forwards, down and to the left. Its right side pumps blood through the lungs, its left side through the rest of the body. On contrast CT the blood in its chambers is bright, outlining the darker muscle wall. Calcified plaques in the coronary arteries, seen on CT, predict the risk of a heart attack.</info>
      <color>#b22222</color>
      <synonym>Myocardium</synonym>
      <synonym>Cardia</synonym>
      <synonym lang="sv">Hjärtat</synonym>
      <synonym lang="sv">Kardia</synonym>
      <synonym lang="de">Cor</synonym>
      <synonym lang="de">Herzmuskel</synonym>
    </label>
    <label>
      <id>29</id>
      <caption>Pericardium</caption>
      <caption lang="la">Pericardium</caption>
      <caption lang="sv">Hjärtsäck</caption>
      <caption lang="de">Herzbeutel</caption>
      <info>A double-walled sac around the heart and the roots of the great vessels. The thin film of fluid inside it lets the heart beat without friction. On CT it is a thin line (under about 2 mm) between the fat outside and the fat on the heart. Fluid filling it quickly (pericardial tamponade) squeezes the heart and is an emergency.</info>
      <color>#e8a09a</color>
      <opacity>0.5</opacity>
      <synonym>Pericardial sac</synonym>
      <synonym lang="sv">Perikard</synonym>
      <synonym lang="sv">Hjärtsäcken</synonym>
      <synonym lang="de">Perikard</synonym>
      <state>ghosted</state>
    </label>
    <label>
      <id>30</id>
      <caption>Aorta</caption>
      <caption lang="la">Aorta</caption>
      <caption lang="sv">Stora kroppspulsådern</caption>
      <caption lang="de">Aorta</caption>
      <info>The largest artery. It rises from the left ventricle, arches over the left main bronchus and descends in front of the spine, carrying all oxygen-rich blood to the body, to divide at the level of the fourth lumbar vertebra. On arterial-phase CT it is very bright (often above 250 HU), and its wall calcifies with age. An abdominal aorta wider than 3 cm is an aneurysm, which can rupture as it grows.</info>
      <color>#dc1e1e</color>
      <synonym>Aortic arch</synonym>
      <synonym lang="sv">Kroppspulsådern</synonym>
      <synonym lang="sv">Stora kroppspulsådern</synonym>
      <synonym lang="de">Hauptschlagader</synonym>
      <synonym lang="de">Aortenbogen</synonym>
    </label>
    <label>
      <id>31</id>
      <caption>Iliac arteries</caption>
      <caption lang="la">Arteriae iliacae</caption>
      <caption lang="sv">Höftbensartärer</caption>
      <caption lang="de">Beckenarterien</caption>
      <info>The common iliac arteries, the end branches of the aorta in front of L4, and their continuation as the external iliac arteries that carry blood to the legs. The internal iliac arteries branching off them supply the pelvic organs. On contrast CT they are bright round vessels along the inner border of the psoas, often with calcified plaques. Narrowing of these arteries causes pain in the buttock and thigh when walking (claudication).</info>
      <color>#e4473f</color>
      <synonym>Common iliac artery</synonym>
      <synonym>External iliac artery</synonym>
      <synonym lang="sv">Iliakaartärer</synonym>
      <synonym lang="sv">Bäckenartärer</synonym>
      <synonym lang="de">Arteriae iliacae</synonym>
      <synonym lang="de">Iliakalarterien</synonym>
    </label>
    <label>
      <id>32</id>
      <caption>Pulmonary arteries</caption>
      <caption lang="la">Truncus pulmonalis et arteriae pulmonales</caption>
      <caption lang="sv">Lungartärer</caption>
      <caption lang="de">Lungenarterien</caption>
      <info>The pulmonary trunk leaves the right ventricle and divides into the right and left pulmonary arteries, which carry oxygen-poor blood into the lungs. The pressure in them is about a fifth of that in the aorta. On CT pulmonary angiography they are the brightest vessels, because the contrast is timed for them. A dark filling defect in them is a pulmonary embolism.</info>
      <color>#3355cc</color>
      <synonym>Pulmonary trunk</synonym>
      <synonym lang="sv">Lungpulsådror</synonym>
      <synonym lang="sv">Truncus pulmonalis</synonym>
      <synonym lang="de">Lungenschlagadern</synonym>
      <synonym lang="de">Truncus pulmonalis</synonym>
    </label>
    <label>
      <id>33</id>
      <caption>Superior vena cava</caption>
      <caption lang="la">Vena cava superior</caption>
      <caption lang="sv">Övre hålvenen</caption>
      <caption lang="de">Obere Hohlvene</caption>
      <info>The large vein that returns blood from the head, neck and arms to the right atrium, running down to the right of the ascending aorta. It is formed by the two brachiocephalic veins behind the first right costal cartilage. On CT after an injection into an arm vein it can be very dense, with streak artefacts. Compression by a tumour causes swelling of the face and arms (superior vena cava syndrome).</info>
      <color>#2f6fd6</color>
      <synonym>SVC</synonym>
      <synonym>Brachiocephalic veins</synonym>
      <synonym lang="sv">Vena cava superior</synonym>
      <synonym lang="sv">Övre hålven</synonym>
      <synonym lang="de">Vena cava superior</synonym>
      <synonym lang="de">Obere Hohlader</synonym>
    </label>
    <label>
      <id>34</id>
      <caption>Inferior vena cava</caption>
      <caption lang="la">Vena cava inferior</caption>
      <caption lang="sv">Nedre hålvenen</caption>
      <caption lang="de">Untere Hohlvene</caption>
      <info>The largest vein of the body. It runs to the right of the aorta, passes behind the liver and through the diaphragm at T8, and returns blood from the lower body to the right atrium. On CT its shape changes with the patient's fluid status, flat when dehydrated and round when overloaded. A filter can be placed in it to catch clots from the leg veins.</info>
      <color>#2457b8</color>
      <synonym>IVC</synonym>
      <synonym lang="sv">Vena cava inferior</synonym>
      <synonym lang="sv">Nedre hålven</synonym>
      <synonym lang="de">Vena cava inferior</synonym>
      <synonym lang="de">Untere Hohlader</synonym>
    </label>
  </group>

  <group>
    <name>Lymphatic system</name>
    <name lang="la">Systema lymphoideum</name>
    <name lang="sv">Lymfsystemet</name>
    <name lang="de">Lymphatisches System</name>
    <info>Organs of the immune system that filter lymph and blood; in the phantom the spleen. Enlarged lymph nodes are an important finding in CT, but they are not modelled here.</info>
    <role>focus</role>
    <label>
      <id>35</id>
      <caption>Spleen</caption>
      <caption lang="la">Splen</caption>
      <caption lang="sv">Mjälte</caption>
      <caption lang="de">Milz</caption>
      <info>A soft, fist-sized organ under the left lower ribs (9th to 11th), behind the stomach. It filters the blood, removes old red cells and stores immune cells. On CT it measures about 45-50 HU without contrast and often enhances in a striped pattern in the arterial phase. It is the organ most often injured in blunt abdominal trauma.</info>
      <color>#7d3c98</color>
      <synonym>Lien</synonym>
      <synonym lang="sv">Lien</synonym>
      <synonym lang="sv">Mjälten</synonym>
      <synonym lang="de">Lien</synonym>
    </label>
  </group>

  <group>
    <name>Digestive system</name>
    <name lang="la">Systema digestorium</name>
    <name lang="sv">Matsmältningsorganen</name>
    <name lang="de">Verdauungssystem</name>
    <info>The digestive tract from the oesophagus to the rectum, with the liver, gallbladder and pancreas that deliver digestive juices into it. Hollow organs are recognised on CT by their walls and their content of fluid and gas.</info>
    <role>focus</role>
    <label>
      <id>36</id>
      <caption>Oesophagus</caption>
      <caption lang="la">Oesophagus</caption>
      <caption lang="sv">Matstrupe</caption>
      <caption lang="de">Speiseröhre</caption>
      <info>A muscular tube about 25 cm long that carries swallowed food from the throat through the chest, behind the trachea and heart, and through the diaphragm into the stomach. Waves of muscle contraction (peristalsis) push the food along. On CT it is a collapsed soft-tissue tube, often with a little air inside, in front of the spine. Acid reflux through a weak lower sphincter causes heartburn and can change its lining (Barrett oesophagus).</info>
      <color>#e3916b</color>
      <synonym>Esophagus</synonym>
      <synonym>Gullet</synonym>
      <synonym lang="sv">Matstrupen</synonym>
      <synonym lang="sv">Esofagus</synonym>
      <synonym lang="de">Ösophagus</synonym>
      <synonym lang="de">Oesophagus</synonym>
    </label>
    <label>
      <id>37</id>
      <caption>Stomach</caption>
      <caption lang="la">Gaster</caption>
      <caption lang="sv">Magsäck</caption>
      <caption lang="de">Magen</caption>
      <info>A J-shaped muscular bag in the left upper abdomen that stores food and starts digesting protein with acid and enzymes. It passes its content in portions through the pylorus into the duodenum. On CT, in a patient lying on the back, swallowed air collects in its front part above the fluid. A perforated ulcer releases free air that CT shows under the diaphragm.</info>
      <color>#eeae7c</color>
      <synonym>Ventriculus</synonym>
      <synonym lang="sv">Magsäcken</synonym>
      <synonym lang="sv">Ventrikel</synonym>
      <synonym lang="de">Gaster</synonym>
      <synonym lang="de">Ventriculus</synonym>
    </label>
    <label>
      <id>38</id>
      <caption>Liver</caption>
      <caption lang="la">Hepar</caption>
      <caption lang="sv">Lever</caption>
      <caption lang="de">Leber</caption>
      <info>The largest internal organ, under the right dome of the diaphragm and reaching across the midline to the left. It processes nutrients, makes bile and plasma proteins, and clears toxins and drugs from the blood, receiving most of its blood through the portal vein. On CT without contrast it measures about 55-65 HU, a little more than the spleen; a fatty liver is darker than the spleen. Its eight Couinaud segments, defined by its veins, guide liver surgery.</info>
      <color>#9c4a2f</color>
      <synonym>Hepar</synonym>
      <synonym lang="sv">Levern</synonym>
      <synonym lang="sv">Hepar</synonym>
      <synonym lang="de">Hepar</synonym>
    </label>
    <label>
      <id>39</id>
      <caption>Gallbladder</caption>
      <caption lang="la">Vesica biliaris</caption>
      <caption lang="sv">Gallblåsa</caption>
      <caption lang="de">Gallenblase</caption>
      <info>A small pear-shaped sac under the liver that stores and concentrates bile and empties it into the duodenum after a meal. Its fundus lies behind the tip of the ninth right costal cartilage. On CT its bile has about water density (0-20 HU) inside a thin wall. A gallstone blocking its outlet causes painful inflammation (acute cholecystitis).</info>
      <color>#3c9a4a</color>
      <synonym>Vesica fellea</synonym>
      <synonym>Cholecyst</synonym>
      <synonym lang="sv">Gallblåsan</synonym>
      <synonym lang="sv">Vesica fellea</synonym>
      <synonym lang="de">Vesica biliaris</synonym>
      <synonym lang="de">Vesica fellea</synonym>
    </label>
    <label>
      <id>40</id>
      <caption>Pancreas</caption>
      <caption lang="la">Pancreas</caption>
      <caption lang="sv">Bukspottkörtel</caption>
      <caption lang="de">Bauchspeicheldrüse</caption>
      <info>A gland that lies across the back of the abdomen behind the stomach, from the curve of the duodenum to the spleen, at about L1-L2. It makes digestive enzymes and the hormones insulin and glucagon. On contrast CT it enhances brightly, with the splenic vein running along its back. Cancer of the pancreatic head can block the bile duct and first show as painless jaundice.</info>
      <color>#f2d26b</color>
      <synonym>Pancreatic gland</synonym>
      <synonym lang="sv">Bukspottskörtel</synonym>
      <synonym lang="sv">Pankreas</synonym>
      <synonym lang="de">Pankreas</synonym>
    </label>
    <label>
      <id>41</id>
      <caption>Small intestine</caption>
      <caption lang="la">Intestinum tenue</caption>
      <caption lang="sv">Tunntarm</caption>
      <caption lang="de">Dünndarm</caption>
      <info>About six metres of coiled bowel (duodenum, jejunum and ileum) in the middle of the abdomen, where most of the food is digested and absorbed. The jejunum lies mostly in the left upper abdomen, the ileum in the right lower abdomen. On CT the loops are up to about 2.5 cm wide and contain fluid and gas. Dilated loops with air-fluid levels suggest a bowel obstruction.</info>
      <color>#f4b6a8</color>
      <synonym>Small bowel</synonym>
      <synonym>Duodenum</synonym>
      <synonym>Jejunum</synonym>
      <synonym>Ileum</synonym>
      <synonym lang="sv">Tunntarmen</synonym>
      <synonym lang="sv">Jejunum</synonym>
      <synonym lang="sv">Ileum</synonym>
      <synonym lang="de">Jejunum</synonym>
      <synonym lang="de">Ileum</synonym>
      <synonym lang="de">Leerdarm</synonym>
      <synonym lang="de">Krummdarm</synonym>
    </label>
    <label>
      <id>42</id>
      <caption>Colon</caption>
      <caption lang="la">Colon</caption>
      <caption lang="sv">Tjocktarm</caption>
      <caption lang="de">Dickdarm</caption>
      <info>The large bowel frames the small intestine: it rises on the right, crosses below the liver and stomach, and descends on the left to the sigmoid colon. It absorbs water and salts and stores faeces. On CT it is recognised by its haustral folds and its mixture of gas (about -1000 HU) and stool. Colorectal cancer, one of the most common cancers, grows from polyps of its lining.</info>
      <color>#d9a36a</color>
      <synonym>Large intestine</synonym>
      <synonym>Large bowel</synonym>
      <synonym lang="sv">Grovtarm</synonym>
      <synonym lang="sv">Kolon</synonym>
      <synonym lang="de">Kolon</synonym>
      <synonym lang="de">Grimmdarm</synonym>
    </label>
    <label>
      <id>43</id>
      <caption>Rectum</caption>
      <caption lang="la">Rectum</caption>
      <caption lang="sv">Ändtarm</caption>
      <caption lang="de">Mastdarm</caption>
      <info>The last part of the large bowel, about 12-15 cm long, which follows the curve of the sacrum and coccyx down to the anal canal. It stores faeces until defecation. On CT it lies behind the bladder (and, in women, the uterus), surrounded by the fat of the mesorectum. The extent of a rectal cancer within this fat decides whether radiotherapy is given before surgery.</info>
      <color>#c78a58</color>
      <synonym>Rectal ampulla</synonym>
      <synonym lang="sv">Rektum</synonym>
      <synonym lang="sv">Ändtarmen</synonym>
      <synonym lang="de">Rektum</synonym>
      <synonym lang="de">Enddarm</synonym>
    </label>
  </group>

  <group>
    <name>Urinary system</name>
    <name lang="la">Systema urinarium</name>
    <name lang="sv">Urinorganen</name>
    <name lang="de">Harnorgane</name>
    <info>The kidneys filter the blood and make urine, which flows through the ureters into the bladder. On contrast CT the kidneys enhance in phases, and late images show the excreted contrast in the urinary tract.</info>
    <role>focus</role>
    <label>
      <id>44</id>
      <caption>Right kidney</caption>
      <caption lang="la">Ren dexter</caption>
      <caption lang="sv">Höger njure</caption>
      <caption lang="de">Rechte Niere</caption>
      <info>A bean-shaped organ behind the abdominal cavity, lying a little lower than the left one because of the liver above it. It filters the blood, makes urine and regulates blood pressure and salt balance. On contrast CT its outer cortex takes up contrast first, then the inner medulla, and later the urine in the collecting system becomes bright. Kidney stones are very bright on unenhanced CT and are the most common cause of acute flank pain.</info>
      <color>#8e2435</color>
      <synonym>Nephros (right)</synonym>
      <synonym lang="sv">Högra njuren</synonym>
      <synonym lang="de">Ren (rechts)</synonym>
    </label>
    <label>
      <id>45</id>
      <caption>Left kidney</caption>
      <caption lang="la">Ren sinister</caption>
      <caption lang="sv">Vänster njure</caption>
      <caption lang="de">Linke Niere</caption>
      <info>The left kidney, next to the spleen and the tail of the pancreas, from about T12 to L3. Each kidney filters about 90 litres of blood plasma a day and returns almost all of it. On CT a normal adult kidney is about 10-12 cm long, with its hilum facing medially towards the spine. The left renal vein passes in front of the aorta to reach the inferior vena cava, where it can be compressed.</info>
      <color>#9e2b3e</color>
      <synonym>Nephros (left)</synonym>
      <synonym lang="sv">Vänstra njuren</synonym>
      <synonym lang="de">Ren (links)</synonym>
    </label>
    <label>
      <id>46</id>
      <caption>Ureters</caption>
      <caption lang="la">Ureteres</caption>
      <caption lang="sv">Urinledare</caption>
      <caption lang="de">Harnleiter</caption>
      <info>Two thin muscular tubes, about 25 cm long, that carry urine from the kidneys down over the psoas muscles into the bladder. Waves of contraction move the urine along, so they are rarely filled along their whole length. On CT they are small dots beside the psoas, bright in late phases when excreted contrast fills them. Kidney stones get stuck at their narrowest points: where they leave the kidney, cross the iliac vessels and enter the bladder.</info>
      <color>#f0c040</color>
      <synonym>Ureter</synonym>
      <synonym lang="sv">Uretärer</synonym>
      <synonym lang="sv">Urinledarna</synonym>
      <synonym lang="de">Ureter</synonym>
    </label>
    <label>
      <id>47</id>
      <caption>Urinary bladder</caption>
      <caption lang="la">Vesica urinaria</caption>
      <caption lang="sv">Urinblåsa</caption>
      <caption lang="de">Harnblase</caption>
      <info>A stretchy muscular bag behind the pubic bones that stores urine and empties it through the urethra. It holds about 400-600 ml and rises into the abdomen as it fills. Filled with urine it appears at about 10 HU in CT, inside a thin wall. Painless blood in the urine is the typical first sign of bladder cancer.</info>
      <color>#f5e28a</color>
      <synonym>Bladder</synonym>
      <synonym lang="sv">Blåsan</synonym>
      <synonym lang="sv">Urinblåsan</synonym>
      <synonym lang="de">Blase</synonym>
      <synonym lang="de">Vesica urinaria</synonym>
    </label>
  </group>

  <group>
    <name>Endocrine system</name>
    <name lang="la">Glandulae endocrinae</name>
    <name lang="sv">Endokrina systemet</name>
    <name lang="de">Endokrine Drüsen</name>
    <info>Glands that release hormones into the blood: the thyroid gland in the neck and the adrenal glands above the kidneys.</info>
    <role>focus</role>
    <label>
      <id>48</id>
      <caption>Thyroid gland</caption>
      <caption lang="la">Glandula thyroidea</caption>
      <caption lang="sv">Sköldkörtel</caption>
      <caption lang="de">Schilddrüse</caption>
      <info>A butterfly-shaped gland in front of the trachea at the base of the neck, its two lobes joined by an isthmus. Its hormones set the metabolic rate. Its iodine content makes it brighter than muscle in CT (about 80-100 HU without contrast). Nodules in it are often found by chance on CT of the neck and chest.</info>
      <color>#a8324a</color>
      <synonym>Thyroid</synonym>
      <synonym lang="sv">Tyreoidea</synonym>
      <synonym lang="sv">Sköldkörteln</synonym>
      <synonym lang="de">Glandula thyreoidea</synonym>
      <synonym lang="de">Thyreoidea</synonym>
    </label>
    <label>
      <id>49</id>
      <caption>Adrenal glands</caption>
      <caption lang="la">Glandulae suprarenales</caption>
      <caption lang="sv">Binjurar</caption>
      <caption lang="de">Nebennieren</caption>
      <info>Two small glands on top of the kidneys: a pyramid on the right behind the inferior vena cava, a crescent on the left. They make adrenaline and cortisol, the hormones of the stress response, and aldosterone, which controls salt balance. On CT their thin limbs (under about 10 mm) are outlined by the surrounding fat. A small nodule that measures under 10 HU without contrast is almost always a benign adenoma.</info>
      <color>#e8892a</color>
      <synonym>Suprarenal glands</synonym>
      <synonym lang="sv">Binjurarna</synonym>
      <synonym lang="sv">Suprarenalkörtlar</synonym>
      <synonym lang="de">Glandulae suprarenales</synonym>
      <synonym lang="de">Suprarenaldrüsen</synonym>
    </label>
  </group>

  <group>
    <name>Nervous system</name>
    <name lang="la">Systema nervosum</name>
    <name lang="sv">Nervsystemet</name>
    <name lang="de">Nervensystem</name>
    <info>The central nervous system inside the trunk: the spinal cord in the vertebral canal. CT shows it only in outline; MRI shows its inner structure.</info>
    <role>focus</role>
    <label>
      <id>50</id>
      <caption>Spinal cord</caption>
      <caption lang="la">Medulla spinalis</caption>
      <caption lang="sv">Ryggmärg</caption>
      <caption lang="de">Rückenmark</caption>
      <info>A cable of nerve tissue in the vertebral canal, surrounded by cerebrospinal fluid, that carries signals between the brain and the body. It ends at about the first lumbar vertebra, below which only the nerve roots of the cauda equina continue. On CT it is a soft-tissue cord in the darker fluid, shown much better by MRI. An injury to it causes loss of movement and feeling below the level of the damage.</info>
      <color>#f4e04d</color>
      <synonym>Medulla spinalis</synonym>
      <synonym lang="sv">Medulla spinalis</synonym>
      <synonym lang="sv">Ryggmärgen</synonym>
      <synonym lang="de">Medulla spinalis</synonym>
    </label>
  </group>
</group>
