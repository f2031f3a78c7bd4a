<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>AsfAmcReader</name>
    <message>
        <source>unexpected end of file: frame %1 (line %2) has no values for bone &apos;%3&apos;</source>
        <translation>文件意外结束：第 %1 帧（第 %2 行）缺少骨骼“%3”的数值</translation>
    </message>
    <message>
        <source>frame %1 (line %2) has no values for bone &apos;%3&apos;</source>
        <translation>第 %1 帧（第 %2 行）缺少骨骼“%3”的数值</translation>
    </message>
    <message>
        <source>loading was cancelled</source>
        <translation>加载已取消</translation>
    </message>
    <message>
        <source>unexpected header &apos;%1&apos; between frames</source>
        <translation>帧之间出现意外的文件头“%1”</translation>
    </message>
    <message>
        <source>&apos;%1&apos; needs a positive frame rate</source>
        <translation>“%1”需要一个正的帧率</translation>
    </message>
    <message>
        <source>%1, line %2: unknown header &apos;%3&apos; ignored</source>
        <translation>%1，第 %2 行：已忽略未知的文件头“%3”</translation>
    </message>
    <message>
        <source>%1, line %2: frame numbers jump from %3 to %4; frames are used in file order</source>
        <translation>%1，第 %2 行：帧号从 %3 跳到 %4；将按文件中的顺序使用各帧</translation>
    </message>
    <message>
        <source>expected a frame number, found &apos;%1&apos;</source>
        <translation>此处应为帧号，实际为“%1”</translation>
    </message>
    <message>
        <source>unexpected &apos;%1&apos; after frame number %2</source>
        <translation>帧号 %2 之后出现意外的“%1”</translation>
    </message>
    <message>
        <source>unknown bone &apos;%1&apos;; the skeleton does not define it</source>
        <translation>未知骨骼“%1”：骨架中没有定义它</translation>
    </message>
    <message>
        <source>bone &apos;%1&apos; appears twice in frame %2</source>
        <translation>骨骼“%1”在第 %2 帧中出现了两次</translation>
    </message>
    <message numerus="yes">
        <source>bone &apos;%1&apos; has %n degree(s) of freedom but the line has %2 value(s)</source>
        <translation>
            <numerusform>骨骼“%1”有 %n 个自由度，但该行有 %2 个数值</numerusform>
        </translation>
    </message>
    <message>
        <source>expected a number, found &apos;%1&apos;</source>
        <translation>此处应为数字，实际为“%1”</translation>
    </message>
    <message>
        <source>the file has no frames</source>
        <translation>文件中没有任何帧</translation>
    </message>
    <message>
        <source>cannot open the file: %1</source>
        <translation>无法打开文件：%1</translation>
    </message>
    <message>
        <source>the file is larger than %1 MiB</source>
        <translation>文件大于 %1 MiB</translation>
    </message>
    <message>
        <source>cannot read the file: %1</source>
        <translation>无法读取文件：%1</translation>
    </message>
    <message>
        <source>no skeleton file found for this motion: expected %1 or a single .asf file in the same folder</source>
        <translation>找不到该运动数据对应的骨架文件：应为 %1，或同一文件夹中唯一的 .asf 文件</translation>
    </message>
    <message>
        <source>%1, line %2: %3</source>
        <translation>%1，第 %2 行：%3</translation>
    </message>
    <message numerus="yes">
        <source>&apos;%1&apos; needs %n number(s)</source>
        <translation>
            <numerusform>“%1”需要 %n 个数字</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&apos;%1&apos; takes %n number(s); unexpected &apos;%2&apos;</source>
        <translation>
            <numerusform>“%1”只接受 %n 个数字；意外的“%2”</numerusform>
        </translation>
    </message>
    <message>
        <source>expected a rotation order such as XYZ</source>
        <translation>此处应为旋转顺序，例如 XYZ</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a rotation order; expected a permutation of XYZ</source>
        <translation>“%1”不是旋转顺序；应为 XYZ 的某种排列</translation>
    </message>
    <message>
        <source>unexpected &apos;%1&apos; after the rotation order</source>
        <translation>旋转顺序之后出现意外的“%1”</translation>
    </message>
    <message>
        <source>the length degree of freedom &apos;l&apos; is not supported</source>
        <translation>不支持长度自由度“l”</translation>
    </message>
    <message>
        <source>unknown root channel &apos;%1&apos;; expected TX, TY, TZ, RX, RY or RZ</source>
        <translation>未知的根关节通道“%1”；应为 TX、TY、TZ、RX、RY 或 RZ</translation>
    </message>
    <message>
        <source>unknown degree of freedom &apos;%1&apos;; expected rx, ry, rz, tx, ty or tz</source>
        <translation>未知的自由度“%1”；应为 rx、ry、rz、tx、ty 或 tz</translation>
    </message>
    <message>
        <source>degree of freedom &apos;%1&apos; is listed twice</source>
        <translation>自由度“%1”被列出了两次</translation>
    </message>
    <message>
        <source>&apos;%1&apos; lists no degrees of freedom</source>
        <translation>“%1”没有列出任何自由度</translation>
    </message>
    <message>
        <source>&apos;%1&apos; needs a value</source>
        <translation>“%1”需要一个值</translation>
    </message>
    <message>
        <source>unknown angle unit &apos;%1&apos;; expected deg or rad</source>
        <translation>未知的角度单位“%1”；应为 deg 或 rad</translation>
    </message>
    <message>
        <source>unknown unit &apos;%1&apos; ignored</source>
        <translation>已忽略未知单位“%1”</translation>
    </message>
    <message>
        <source>unknown root property &apos;%1&apos; ignored</source>
        <translation>已忽略未知的根关节属性“%1”</translation>
    </message>
    <message>
        <source>the bone that starts on line %1 has no name</source>
        <translation>从第 %1 行开始的骨骼没有名称</translation>
    </message>
    <message>
        <source>bone &apos;%1&apos; is defined twice</source>
        <translation>骨骼“%1”被定义了两次</translation>
    </message>
    <message numerus="yes">
        <source>more than %n bones</source>
        <translation>
            <numerusform>骨骼数超过 %n 个</numerusform>
        </translation>
    </message>
    <message>
        <source>bone &apos;%1&apos; has a length but no direction</source>
        <translation>骨骼“%1”有长度但没有方向</translation>
    </message>
    <message>
        <source>expected &apos;begin&apos; to start a bone, found &apos;%1&apos;</source>
        <translation>骨骼应以“begin”开始，实际为“%1”</translation>
    </message>
    <message>
        <source>the bone that starts on line %1 has no &apos;end&apos;</source>
        <translation>从第 %1 行开始的骨骼缺少“end”</translation>
    </message>
    <message>
        <source>&apos;name&apos; takes exactly one word</source>
        <translation>“name”只能是一个单词</translation>
    </message>
    <message>
        <source>a bone cannot be called &apos;root&apos;</source>
        <translation>骨骼不能命名为“root”</translation>
    </message>
    <message>
        <source>&apos;id&apos; needs a whole number</source>
        <translation>“id”需要一个整数</translation>
    </message>
    <message>
        <source>a bone length cannot be negative</source>
        <translation>骨骼长度不能为负数</translation>
    </message>
    <message>
        <source>&apos;axis&apos; needs three angles and a rotation order</source>
        <translation>“axis”需要三个角度和一个旋转顺序</translation>
    </message>
    <message>
        <source>unknown bone property &apos;%1&apos; ignored</source>
        <translation>已忽略未知的骨骼属性“%1”</translation>
    </message>
    <message>
        <source>unexpected &apos;%1&apos; after the end of :hierarchy</source>
        <translation>:hierarchy 结束之后出现意外的“%1”</translation>
    </message>
    <message>
        <source>expected &apos;begin&apos; in :hierarchy, found &apos;%1&apos;</source>
        <translation>:hierarchy 中应为“begin”，实际为“%1”</translation>
    </message>
    <message>
        <source>the hierarchy refers to bone &apos;%1&apos;, which :bonedata does not define</source>
        <translation>层级引用了骨骼“%1”，但 :bonedata 中没有定义它</translation>
    </message>
    <message>
        <source>&apos;%1&apos; lists no child bones</source>
        <translation>“%1”没有列出任何子骨骼</translation>
    </message>
    <message>
        <source>the root cannot be the child of another bone</source>
        <translation>根关节不能是其他骨骼的子骨骼</translation>
    </message>
    <message>
        <source>bone &apos;%1&apos; already has the parent &apos;%2&apos;</source>
        <translation>骨骼“%1”已有父骨骼“%2”</translation>
    </message>
    <message>
        <source>bone &apos;%1&apos; cannot be its own child</source>
        <translation>骨骼“%1”不能是自己的子骨骼</translation>
    </message>
    <message>
        <source>:hierarchy has no &apos;end&apos;</source>
        <translation>:hierarchy 缺少“end”</translation>
    </message>
    <message>
        <source>unknown section &apos;%1&apos; ignored</source>
        <translation>已忽略未知的段“%1”</translation>
    </message>
    <message>
        <source>unexpected &apos;%1&apos; after &apos;%2&apos;</source>
        <translation>“%2”之后出现意外的“%1”</translation>
    </message>
    <message>
        <source>expected a section such as &apos;:root&apos; or &apos;:bonedata&apos;, found &apos;%1&apos;</source>
        <translation>此处应为“:root”或“:bonedata”等段，实际为“%1”</translation>
    </message>
    <message>
        <source>unexpected end of file: the bone that starts on line %1 has no &apos;end&apos;</source>
        <translation>文件意外结束：从第 %1 行开始的骨骼缺少“end”</translation>
    </message>
    <message>
        <source>unexpected end of file: :hierarchy has no &apos;end&apos;</source>
        <translation>文件意外结束：:hierarchy 缺少“end”</translation>
    </message>
    <message>
        <source>the file has no :root section; is it an ASF skeleton?</source>
        <translation>文件中没有 :root 段；这是 ASF 骨架文件吗？</translation>
    </message>
    <message>
        <source>the file has no :hierarchy section</source>
        <translation>文件中没有 :hierarchy 段</translation>
    </message>
    <message>
        <source>the :root section has no &apos;order&apos;</source>
        <translation>:root 段缺少“order”</translation>
    </message>
    <message numerus="yes">
        <source>the hierarchy is nested more than %n levels deep</source>
        <translation>
            <numerusform>层级嵌套超过 %n 层</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: bone &apos;%2&apos; is not connected to the root in :hierarchy; it is ignored</source>
        <translation>%1：骨骼“%2”在 :hierarchy 中没有连接到根关节，已忽略</translation>
    </message>
    <message numerus="yes">
        <source>more than %n frames</source>
        <translation>
            <numerusform>超过 %n 帧</numerusform>
        </translation>
    </message>
    <message>
        <source>line %1 is longer than %2; this does not look like an ASF skeleton file</source>
        <translation>第 %1 行超过 %2；这不像是 ASF 骨架文件</translation>
    </message>
    <message>
        <source>line %1 is longer than %2; this does not look like an AMC motion file</source>
        <translation>第 %1 行超过 %2；这不像是 AMC 运动文件</translation>
    </message>
    <message>
        <source>line %1 contains a NUL byte (binary data); this does not look like an ASF skeleton file</source>
        <translation>第 %1 行含有 NUL 字节（二进制数据）；这不像是 ASF 骨架文件</translation>
    </message>
    <message>
        <source>line %1 contains a NUL byte (binary data); this does not look like an AMC motion file</source>
        <translation>第 %1 行含有 NUL 字节（二进制数据）；这不像是 AMC 运动文件</translation>
    </message>
</context>
<context>
    <name>AssimpReader</name>
    <message>
        <source>%1 is larger than %2 bytes</source>
        <translation>%1 大于 %2 字节</translation>
    </message>
    <message>
        <source>%1 is empty</source>
        <translation>%1 是空文件</translation>
    </message>
    <message>
        <source>unknown error</source>
        <translation>未知错误</translation>
    </message>
    <message>
        <source>%1 holds %2 animations; this take is number %3, &apos;%4&apos;</source>
        <translation>%1 包含 %2 个动画；此运动序列是第 %3 个“%4”</translation>
    </message>
    <message>
        <source>no animation in %1</source>
        <translation>%1 中没有动画</translation>
    </message>
    <message>
        <source>%1 has no animation number %2 (it holds %3)</source>
        <translation>%1 中没有第 %2 个动画（共有 %3 个）</translation>
    </message>
    <message>
        <source>the node hierarchy of %1 is deeper than %2 levels or has more than %3 nodes</source>
        <translation>%1 的节点层级超过 %2 层或节点多于 %3 个</translation>
    </message>
    <message>
        <source>the animation in %1 has keys that are not numbers or go back in time</source>
        <translation>%1 中的动画有非数值的关键帧或时间倒退的关键帧</translation>
    </message>
    <message>
        <source>no animation in %1: its animation &apos;%2&apos; moves none of its nodes</source>
        <translation>%1 中没有动画：其动画“%2”没有移动任何节点</translation>
    </message>
    <message>
        <source>the skeleton of %1 has more than %2 joints</source>
        <translation>%1 的骨架多于 %2 个关节</translation>
    </message>
    <message>
        <source>the animation in %1 has an unusable frame rate (%2 frames per second)</source>
        <translation>%1 中的动画帧率无法使用（每秒 %2 帧）</translation>
    </message>
    <message>
        <source>the animation in %1 is too long (%2 s at %3 frames per second)</source>
        <translation>%1 中的动画过长（%2 秒，每秒 %3 帧）</translation>
    </message>
    <message numerus="yes">
        <source>%n joint(s) have no keys in the animation and keep their rest pose: %1</source>
        <translation>
            <numerusform>%n 个关节在动画中没有关键帧，保持其静止姿态：%1</numerusform>
        </translation>
    </message>
    <message>
        <source>non-uniform node scale in %1 is read as its average</source>
        <translation>%1 中不均匀的节点缩放按其平均值读取</translation>
    </message>
    <message>
        <source>%1 declares %2 frames per second but has keys at %3 per second; the take follows the keys</source>
        <translation>%1 声明每秒 %2 帧，但关键帧为每秒 %3 个；运动序列按关键帧读取</translation>
    </message>
    <message>
        <source>Assimp did not finish reading %1 within %2 s; the import was stopped (it runs in a helper process)</source>
        <translation>Assimp 未能在 %2 秒内读完 %1；已停止导入（导入在辅助进程中运行）</translation>
    </message>
    <message>
        <source>Assimp crashed while reading %1; only this import was lost (FBX, glTF and Collada files are read in a helper process)</source>
        <translation>Assimp 在读取 %1 时崩溃；只丢失了这次导入（FBX、glTF 和 Collada 文件在辅助进程中读取）</translation>
    </message>
    <message>
        <source>the import helper %1 gave no take for %2 (exit code %3)</source>
        <translation>导入辅助程序 %1 没有返回 %2 的运动序列（退出码 %3）</translation>
    </message>
    <message>
        <source>the animation in %1 would be %2 frames sampled from only %3 keys per channel</source>
        <translation>%1 中的动画每个通道只有 %3 个关键帧，却要采样成 %2 帧</translation>
    </message>
    <message>
        <source>not a readable %1 file (cut short or damaged?): %2</source>
        <translation>不是可读取的 %1 文件（可能不完整或已损坏）：%2</translation>
    </message>
</context>
<context>
    <name>BoneMap</name>
    <message>
        <source>left upper arm</source>
        <translation>左上臂</translation>
    </message>
    <message>
        <source>left forearm</source>
        <translation>左前臂</translation>
    </message>
    <message>
        <source>right upper arm</source>
        <translation>右上臂</translation>
    </message>
    <message>
        <source>right forearm</source>
        <translation>右前臂</translation>
    </message>
    <message>
        <source>left thigh</source>
        <translation>左大腿</translation>
    </message>
    <message>
        <source>left shin</source>
        <translation>左小腿</translation>
    </message>
    <message>
        <source>right thigh</source>
        <translation>右大腿</translation>
    </message>
    <message>
        <source>right shin</source>
        <translation>右小腿</translation>
    </message>
    <message>
        <source>central bone (root to chest)</source>
        <translation>中心骨骼（根关节到胸部）</translation>
    </message>
    <message>
        <source>%1: expected %2</source>
        <translation>%1：应为%2</translation>
    </message>
    <message numerus="yes">
        <source>Could not find %n feature bone(s) from the joint names: %1. Map them by hand: for each bone choose the joint nearer the root and the joint farther from it.
%2</source>
        <translation>
            <numerusform>无法根据关节名称找到 %n 段特征骨骼：%1。请手动映射：为每段骨骼选择靠近根关节的关节和远离根关节的关节。
%2</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: there is no joint &quot;%2&quot;</source>
        <translation>%1：没有名为“%2”的关节</translation>
    </message>
    <message>
        <source>%1: both ends are the joint &quot;%2&quot;</source>
        <translation>%1：两端都是关节“%2”</translation>
    </message>
    <message>
        <source>The bone map names joints this skeleton does not have (%1). Choose existing joints for each bone:
%2</source>
        <translation>骨骼映射中引用了该骨架没有的关节（%1）。请为每段骨骼选择已有的关节：
%2</translation>
    </message>
    <message>
        <source>a shoulder joint (%1) with an elbow joint below it</source>
        <translation>一个肩关节（%1）及其下方的肘关节</translation>
    </message>
    <message>
        <source>an elbow joint (%1) with a wrist joint below it (%2)</source>
        <translation>一个肘关节（%1）及其下方的腕关节（%2）</translation>
    </message>
    <message>
        <source>a hip joint (%1) with a knee joint below it</source>
        <translation>一个髋关节（%1）及其下方的膝关节</translation>
    </message>
    <message>
        <source>a knee joint (%1) with an ankle joint below it (%2)</source>
        <translation>一个膝关节（%1）及其下方的踝关节（%2）</translation>
    </message>
    <message>
        <source>a root joint (%1) and a chest joint above it that carries both arms (%2)</source>
        <translation>一个根关节（%1）及其上方连接双臂的胸部关节（%2）</translation>
    </message>
    <message>
        <source>%1: expected [&quot;fromJoint&quot;, &quot;toJoint&quot;]</source>
        <translation>%1：应为 [&quot;起始关节&quot;, &quot;终止关节&quot;]</translation>
    </message>
    <message>
        <source>cannot read the bone map: %1</source>
        <translation>无法读取骨骼映射：%1</translation>
    </message>
    <message>
        <source>not a JSON bone map: %1</source>
        <translation>不是 JSON 格式的骨骼映射：%1</translation>
    </message>
    <message>
        <source>expected a JSON object of feature bones</source>
        <translation>应为特征骨骼的 JSON 对象</translation>
    </message>
</context>
<context>
    <name>BvhReader</name>
    <message>
        <source>expected &apos;Frames:&apos; after MOTION, found %1</source>
        <translation>MOTION 之后应为“Frames:”，实际为 %1</translation>
    </message>
    <message>
        <source>expected &apos;Frame Time:&apos; after the frame count, found %1</source>
        <translation>帧数之后应为“Frame Time:”，实际为 %1</translation>
    </message>
    <message>
        <source>end of file</source>
        <translation>文件末尾</translation>
    </message>
    <message>
        <source>the file is UTF-16 encoded; BVH files must be ASCII or UTF-8</source>
        <translation>文件是 UTF-16 编码；BVH 文件必须是 ASCII 或 UTF-8 编码</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>文件为空</translation>
    </message>
    <message>
        <source>the file contains only whitespace</source>
        <translation>文件只包含空白字符</translation>
    </message>
    <message>
        <source>expected HIERARCHY at the start of a BVH file, found %1</source>
        <translation>BVH 文件应以 HIERARCHY 开头，实际为 %1</translation>
    </message>
    <message>
        <source>the HIERARCHY has no ROOT joint</source>
        <translation>HIERARCHY 中没有 ROOT 关节</translation>
    </message>
    <message>
        <source>unexpected &apos;}&apos; outside of any joint (unbalanced braces)</source>
        <translation>在所有关节之外出现意外的“}”（花括号不匹配）</translation>
    </message>
    <message>
        <source>expected ROOT, found %1</source>
        <translation>此处应为 ROOT，实际为 %1</translation>
    </message>
    <message>
        <source>expected ROOT or MOTION, found %1</source>
        <translation>此处应为 ROOT 或 MOTION，实际为 %1</translation>
    </message>
    <message>
        <source>the file ends inside joint &apos;%1&apos; opened at line %2 (missing &apos;}&apos;)</source>
        <translation>文件在第 %2 行开始的关节“%1”内部结束（缺少“}”）</translation>
    </message>
    <message>
        <source>an End Site cannot have CHANNELS</source>
        <translation>End Site 不能有 CHANNELS</translation>
    </message>
    <message>
        <source>an End Site cannot have child joints</source>
        <translation>End Site 不能有子关节</translation>
    </message>
    <message>
        <source>expected &apos;Site&apos; after &apos;End&apos;, found %1</source>
        <translation>“End”之后应为“Site”，实际为 %1</translation>
    </message>
    <message>
        <source>expected &apos;}&apos; to close joint &apos;%1&apos; opened at line %2, found %3</source>
        <translation>此处应为“}”以结束第 %2 行开始的关节“%1”，实际为 %3</translation>
    </message>
    <message>
        <source>unexpected &apos;{&apos; in joint &apos;%1&apos;</source>
        <translation>关节“%1”中出现意外的“{”</translation>
    </message>
    <message>
        <source>unexpected %1 in joint &apos;%2&apos;; expected OFFSET, CHANNELS, JOINT, End Site or &apos;}&apos;</source>
        <translation>关节“%2”中出现意外的 %1；应为 OFFSET、CHANNELS、JOINT、End Site 或“}”</translation>
    </message>
    <message>
        <source>the joints are nested more than %1 levels deep</source>
        <translation>关节嵌套超过 %1 层</translation>
    </message>
    <message>
        <source>more than %1 joints (End Sites included)</source>
        <translation>关节数超过 %1 个（含 End Site）</translation>
    </message>
    <message>
        <source>expected a joint name after ROOT</source>
        <translation>ROOT 之后应为关节名称</translation>
    </message>
    <message>
        <source>expected a joint name after JOINT</source>
        <translation>JOINT 之后应为关节名称</translation>
    </message>
    <message>
        <source>expected &apos;{&apos; after &apos;%1&apos;, found %2</source>
        <translation>“%1”之后应为“{”，实际为 %2</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; has a second OFFSET</source>
        <translation>关节“%1”有第二个 OFFSET</translation>
    </message>
    <message>
        <source>the file ends inside the OFFSET of joint &apos;%1&apos;</source>
        <translation>文件在关节“%1”的 OFFSET 中间结束</translation>
    </message>
    <message>
        <source>OFFSET of joint &apos;%1&apos; is not a finite number: %2</source>
        <translation>关节“%1”的 OFFSET 不是有限数值：%2</translation>
    </message>
    <message>
        <source>OFFSET of joint &apos;%1&apos; needs 3 numbers; found %2</source>
        <translation>关节“%1”的 OFFSET 需要 3 个数字；实际为 %2</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; has a second CHANNELS line</source>
        <translation>关节“%1”有第二个 CHANNELS 行</translation>
    </message>
    <message>
        <source>expected the number of channels after CHANNELS, found %1</source>
        <translation>CHANNELS 之后应为通道数，实际为 %1</translation>
    </message>
    <message>
        <source>CHANNELS %1 is out of range; a joint has 0 to 6 channels</source>
        <translation>CHANNELS %1 超出范围；一个关节有 0 到 6 个通道</translation>
    </message>
    <message numerus="yes">
        <source>CHANNELS declares %1 channels but the line lists %n</source>
        <translation>
            <numerusform>CHANNELS 声明了 %1 个通道，但该行列出了 %n 个</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown channel %1 (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)</source>
        <translation>未知通道 %1（应为 Xposition、Yposition、Zposition、Xrotation、Yrotation 或 Zrotation）</translation>
    </message>
    <message>
        <source>channel %1 appears twice in joint &apos;%2&apos;</source>
        <translation>通道 %1 在关节“%2”中出现了两次</translation>
    </message>
    <message>
        <source>CHANNELS declares %1 channels but the line lists more</source>
        <translation>CHANNELS 声明了 %1 个通道，但该行列出的更多</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; has no OFFSET</source>
        <translation>关节“%1”没有 OFFSET</translation>
    </message>
    <message>
        <source>the frame count cannot be negative: %1</source>
        <translation>帧数不能为负数：%1</translation>
    </message>
    <message>
        <source>Frames: %1 is more than the %2 frames a take may have</source>
        <translation>Frames: %1 超过了运动序列允许的最大帧数 %2</translation>
    </message>
    <message>
        <source>expected the number of frames after &apos;Frames:&apos;, found %1</source>
        <translation>“Frames:”之后应为帧数，实际为 %1</translation>
    </message>
    <message>
        <source>expected the frame time in seconds after &apos;Frame Time:&apos;, found %1</source>
        <translation>“Frame Time:”之后应为以秒为单位的帧时长，实际为 %1</translation>
    </message>
    <message>
        <source>the frame time must be a finite number, found %1</source>
        <translation>帧时长必须是有限数值，实际为 %1</translation>
    </message>
    <message>
        <source>the frame time must be positive, found %1</source>
        <translation>帧时长必须为正数，实际为 %1</translation>
    </message>
    <message>
        <source>unexpected %1 after the frame time</source>
        <translation>帧时长之后出现意外的 %1</translation>
    </message>
    <message>
        <source>the file ends in the middle of frame %1 (%2 of %3 values); it is truncated</source>
        <translation>文件在第 %1 帧中间结束（共 %3 个数值，只有 %2 个）；文件不完整</translation>
    </message>
    <message>
        <source>frame %1 has %2 values, expected %3</source>
        <translation>第 %1 帧有 %2 个数值，应为 %3 个</translation>
    </message>
    <message>
        <source>frame %1 has more than the %2 values the hierarchy defines</source>
        <translation>第 %1 帧的数值多于层级定义的 %2 个</translation>
    </message>
    <message>
        <source>expected a number in frame %1, found &apos;%2&apos; (BVH numbers use a decimal point, not a comma)</source>
        <translation>第 %1 帧中此处应为数字，实际为“%2”（BVH 数字使用小数点，而不是逗号）</translation>
    </message>
    <message>
        <source>expected a number in frame %1, found &apos;%2&apos;</source>
        <translation>第 %1 帧中此处应为数字，实际为“%2”</translation>
    </message>
    <message>
        <source>frame %1 contains &apos;%2&apos;, which is not a finite number</source>
        <translation>第 %1 帧包含“%2”，它不是有限数值</translation>
    </message>
    <message>
        <source>the value &apos;%2&apos; in frame %1 is out of range</source>
        <translation>第 %1 帧中的数值“%2”超出范围</translation>
    </message>
    <message>
        <source>the take has more than %1 frames, more than MocapCut can load</source>
        <translation>该运动序列超过 %1 帧，超出了 MocapCut 能加载的上限</translation>
    </message>
    <message>
        <source>not enough memory to load the motion data</source>
        <translation>内存不足，无法加载运动数据</translation>
    </message>
    <message>
        <source>loading was cancelled</source>
        <translation>加载已取消</translation>
    </message>
    <message>
        <source>invalid motion data</source>
        <translation>无效的运动数据</translation>
    </message>
    <message>
        <source>the file is larger than %1 bytes</source>
        <translation>文件大于 %1 字节</translation>
    </message>
    <message numerus="yes">
        <source>Frames: says %n frame(s) but no motion rows follow; the file is truncated</source>
        <translation>
            <numerusform>Frames: 声明了 %n 帧，但后面没有运动数据行；文件不完整</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Frames: says %1 but %n row(s) follow; using the rows</source>
        <translation>
            <numerusform>Frames: 声明了 %1 帧，但后面有 %n 行；将按实际行数读取</numerusform>
        </translation>
    </message>
    <message>
        <source>cannot open the file: %1</source>
        <translation>无法打开文件：%1</translation>
    </message>
    <message>
        <source>the first %1 of the file hold no complete MOTION header; this does not look like a BVH file</source>
        <translation>文件的前 %1 中没有完整的 MOTION 头；这不像是 BVH 文件</translation>
    </message>
    <message>
        <source>line %1 is longer than %2; this does not look like a BVH file</source>
        <translation>第 %1 行超过 %2；这不像是 BVH 文件</translation>
    </message>
    <message>
        <source>the file ends in binary data (a NUL byte at byte %1 of %2); it is damaged or incomplete</source>
        <translation>文件末尾是二进制数据（第 %1 字节为 NUL，共 %2）；文件已损坏或不完整</translation>
    </message>
    <message>
        <source>the last line of the file is longer than %1; the file is damaged or not a BVH file</source>
        <translation>文件最后一行超过 %1；文件已损坏或不是 BVH 文件</translation>
    </message>
    <message>
        <source>the file ends in the middle of a value of frame %1 (&apos;%2&apos;); it is truncated</source>
        <translation>文件在第 %1 帧的一个数值中间结束（“%2”）；文件不完整</translation>
    </message>
</context>
<context>
    <name>BvhWriter</name>
    <message>
        <source>cannot write a BVH file without joints</source>
        <translation>无法写出没有关节的 BVH 文件</translation>
    </message>
    <message>
        <source>the motion has %1 channels but the skeleton %2</source>
        <translation>运动数据有 %1 个通道，但骨架有 %2 个</translation>
    </message>
    <message>
        <source>frames %1 to %2 are outside the take&apos;s %3 frames</source>
        <translation>第 %1 帧到第 %2 帧超出了运动序列的 %3 帧</translation>
    </message>
    <message>
        <source>the frame time %1 is not a positive number</source>
        <translation>帧时长 %1 不是正数</translation>
    </message>
    <message>
        <source>joint &apos;%1&apos; comes before its parent</source>
        <translation>关节“%1”出现在其父关节之前</translation>
    </message>
    <message>
        <source>End Site &apos;%1&apos; cannot have child joints</source>
        <translation>End Site“%1”不能有子关节</translation>
    </message>
    <message>
        <source>End Site &apos;%1&apos; cannot have channels</source>
        <translation>End Site“%1”不能有通道</translation>
    </message>
    <message>
        <source>the joint name &apos;%1&apos; cannot be written to BVH</source>
        <translation>关节名称“%1”无法写入 BVH</translation>
    </message>
    <message>
        <source>the offset of joint &apos;%1&apos; is not finite</source>
        <translation>关节“%1”的偏移量不是有限数值</translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation>无法写入：%1</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>cannot save %1: %2</source>
        <translation>无法保存 %1：%2</translation>
    </message>
</context>
<context>
    <name>Cli</name>
    <message>
        <source>%1: %2
Try &apos;%1 --help&apos; for more information.
</source>
        <translation>%1：%2
请运行“%1 --help”获取更多信息。
</translation>
    </message>
    <message>
        <source>%1: %2
</source>
        <translation>%1：%2
</translation>
    </message>
    <message>
        <source>Detector to use: %1 (default %2).</source>
        <translation>使用的检测方法：%1（默认 %2）。</translation>
    </message>
    <message>
        <source>Low-pass cutoff of the feature signal in Hz (default %1).</source>
        <translation>特征信号低通滤波的截止频率，单位 Hz（默认 %1）。</translation>
    </message>
    <message>
        <source>Minimum gap between cuts in seconds, for detectors that use it (default: the detector&apos;s own).</source>
        <translation>分割点之间的最小间隔，单位为秒，适用于使用该参数的检测方法（默认：由检测方法决定）。</translation>
    </message>
    <message>
        <source>unknown method &apos;%1&apos;; available: %2</source>
        <translation>未知的检测方法“%1”；可用的方法：%2</translation>
    </message>
    <message>
        <source>--param must be a number from 0 to 1, not &apos;%1&apos;</source>
        <translation>--param 必须是 0 到 1 之间的数字，而不是“%1”</translation>
    </message>
    <message>
        <source>--cutoff must be a positive frequency in Hz, not &apos;%1&apos;</source>
        <translation>--cutoff 必须是以 Hz 为单位的正频率，而不是“%1”</translation>
    </message>
    <message>
        <source>--min-gap must be a number of seconds (0 or more), not &apos;%1&apos;</source>
        <translation>--min-gap 必须是以秒为单位的数字（0 或更大），而不是“%1”</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>帧</translation>
    </message>
    <message>
        <source>time s</source>
        <translation>秒</translation>
    </message>
    <message>
        <source>kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>swing L</source>
        <translation>左振幅</translation>
    </message>
    <message>
        <source>swing R</source>
        <translation>右振幅</translation>
    </message>
    <message>
        <source>ratio</source>
        <translation>比值</translation>
    </message>
    <message>
        <source>load %1 ms, analysis %2 ms</source>
        <translation>加载 %1 毫秒，分析 %2 毫秒</translation>
    </message>
    <message>
        <source>Detect cut candidates (readable table, or JSON with --json / --jsonl).</source>
        <translation>检测候选分割点（输出易读的表格，或用 --json / --jsonl 输出 JSON）。</translation>
    </message>
    <message>
        <source>Print JSON: one indented object for one file, one object per line for several.</source>
        <translation>输出 JSON：单个文件输出一个缩进的对象，多个文件时每行一个对象。</translation>
    </message>
    <message>
        <source>Print JSON Lines: one compact object per file and line.</source>
        <translation>输出 JSON Lines：每个文件一行，每行一个紧凑的对象。</translation>
    </message>
    <message>
        <source>detect needs at least one FILE</source>
        <translation>detect 至少需要一个 FILE</translation>
    </message>
    <message>
        <source>Print per-frame features as CSV: frame, the 8 bone angles, Q and filtered Q (degrees).</source>
        <translation>以 CSV 格式输出逐帧特征：帧号、8 个骨骼夹角、Q 和滤波后的 Q（单位：度）。</translation>
    </message>
    <message>
        <source>Comma-separated values with a header line (the default and only format).</source>
        <translation>带表头行的逗号分隔值（默认且唯一的格式）。</translation>
    </message>
    <message>
        <source>features needs exactly one FILE</source>
        <translation>features 只需要一个 FILE</translation>
    </message>
    <message>
        <source>no joints found for the %1</source>
        <translation>找不到%1对应的关节</translation>
    </message>
    <message>
        <source>Print a take&apos;s joints, frames, frame time, channels, warnings and bone map as JSON.</source>
        <translation>以 JSON 格式输出运动序列的关节、帧数、帧时长、通道、警告和骨骼映射。</translation>
    </message>
    <message>
        <source>info needs exactly one FILE</source>
        <translation>info 只需要一个 FILE</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>命令：</translation>
    </message>
    <message>
        <source>Exit codes: 0 success, 1 usage error, 2 unreadable or unusable input file.</source>
        <translation>退出码：0 成功，1 用法错误，2 输入文件无法读取或无法使用。</translation>
    </message>
    <message>
        <source>Language of messages, e.g. en or zh_CN.</source>
        <translation>消息的语言，例如 en 或 zh_CN。</translation>
    </message>
    <message>
        <source>no command given</source>
        <translation>没有指定命令</translation>
    </message>
    <message>
        <source>unknown command &apos;%1&apos;; the commands are: %2</source>
        <translation>未知命令“%1”；可用的命令：%2</translation>
    </message>
    <message>
        <source>method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>tol s</source>
        <translation>容差 s</translation>
    </message>
    <message>
        <source>P %</source>
        <translation>查准%</translation>
    </message>
    <message>
        <source>R %</source>
        <translation>查全%</translation>
    </message>
    <message>
        <source>F1 %</source>
        <translation>F1 %</translation>
    </message>
    <message>
        <source>match/det/true</source>
        <translation>匹配/检出/真值</translation>
    </message>
    <message>
        <source>|off| s</source>
        <translation>|偏移| s</translation>
    </message>
    <message>
        <source>edits</source>
        <translation>编辑</translation>
    </message>
    <message>
        <source>by hand</source>
        <translation>手工</translation>
    </message>
    <message>
        <source>ms/clip</source>
        <translation>毫秒/片段</translation>
    </message>
    <message>
        <source>  %1 candidates: %2
</source>
        <translation>  %1 的候选分割点：%2
</translation>
    </message>
    <message>
        <source>%1: no take found; its cuts count as missed
</source>
        <translation>%1：找不到运动序列；其分割点计为漏检
</translation>
    </message>
    <message>
        <source>ms/10k frames</source>
        <translation>毫秒/万帧</translation>
    </message>
    <message>
        <source>%1: cannot write the chart (use .png or .jpg)
</source>
        <translation>%1：无法写入图表（请使用 .png 或 .jpg）
</translation>
    </message>
    <message>
        <source>Score detectors against ground-truth cuts: precision, recall, F1, offsets, edits, timing.</source>
        <translation>以真值标注的分割点评估检测方法：查准率、查全率、F1、偏移、编辑次数、耗时。</translation>
    </message>
    <message>
        <source>The take (.bvh or .amc) that GT.json annotates.</source>
        <translation>GT.json 所标注的运动序列（.bvh 或 .amc）。</translation>
    </message>
    <message>
        <source>Ground-truth JSON of TAKE (format of score_cuts.py).</source>
        <translation>TAKE 的真值标注 JSON（score_cuts.py 的格式）。</translation>
    </message>
    <message>
        <source>Folder of ground-truth JSON files; each names its take (&quot;take&quot;, or the file name).</source>
        <translation>存放真值标注 JSON 文件的文件夹；每个文件指明其运动序列（“take”字段或文件名）。</translation>
    </message>
    <message>
        <source>Folder with the takes &lt;take&gt;.bvh (or .amc) for --gt-dir.</source>
        <translation>供 --gt-dir 使用的、存放运动序列 &lt;take&gt;.bvh（或 .amc）的文件夹。</translation>
    </message>
    <message>
        <source>Detector to score: %1, or all (default all).</source>
        <translation>要评估的检测方法：%1，或 all（默认 all）。</translation>
    </message>
    <message>
        <source>Detector sensitivity, 0 to 1 (default %1).</source>
        <translation>检测灵敏度，0 到 1（默认 %1）。</translation>
    </message>
    <message>
        <source>Evaluate only at this tolerance in seconds (default: 0.25, 0.5 and 1.0).</source>
        <translation>只在此容差（秒）下评估（默认：0.25、0.5 和 1.0）。</translation>
    </message>
    <message>
        <source>A matched cut closer than this to its true cut needs no drag (default %1 s).</source>
        <translation>与真值分割点的距离小于此值的匹配分割点无需拖动（默认 %1 秒）。</translation>
    </message>
    <message>
        <source>Print JSON instead of tables.</source>
        <translation>输出 JSON 而不是表格。</translation>
    </message>
    <message>
        <source>Write a chart of the (first) take: signal, true cuts, each detector&apos;s candidates (.png).</source>
        <translation>为（第一个）运动序列绘制图表：特征信号、真值分割点、各检测方法的候选分割点（.png）。</translation>
    </message>
    <message>
        <source>--gt-dir needs --take-dir and no --gt or TAKE</source>
        <translation>--gt-dir 需要配合 --take-dir 使用，且不能同时指定 --gt 或 TAKE</translation>
    </message>
    <message>
        <source>no such folder: %1</source>
        <translation>文件夹不存在：%1</translation>
    </message>
    <message>
        <source>evaluate needs --gt GT.json and one TAKE, or --gt-dir and --take-dir</source>
        <translation>evaluate 需要 --gt GT.json 和一个 TAKE，或者 --gt-dir 和 --take-dir</translation>
    </message>
    <message>
        <source>%1: no take %1.bvh or .amc in the take folder
</source>
        <translation>%1：运动序列文件夹中没有 %1.bvh 或 .amc
</translation>
    </message>
    <message>
        <source>unknown method &apos;%1&apos;; available: %2, all</source>
        <translation>未知的检测方法“%1”；可用的方法：%2、all</translation>
    </message>
    <message>
        <source>--tol must be a number of seconds, not &apos;%1&apos;</source>
        <translation>--tol 必须是以秒为单位的数字，而不是“%1”</translation>
    </message>
    <message>
        <source>--drag-tol must be a number of seconds, not &apos;%1&apos;</source>
        <translation>--drag-tol 必须是以秒为单位的数字，而不是“%1”</translation>
    </message>
    <message>
        <source>Output folder (created if needed).</source>
        <translation>输出文件夹（不存在时会自动创建）。</translation>
    </message>
    <message>
        <source>Take only: cut frames, comma separated (e.g. 120,560).</source>
        <translation>仅用于运动序列：分割点所在的帧，用逗号分隔（例如 120,560）。</translation>
    </message>
    <message>
        <source>File name template: {take} {index} {index:02} {label} {start} {end} {frames} (default %1).</source>
        <translation>文件名模板：{take} {index} {index:02} {label} {start} {end} {frames}（默认 %1）。</translation>
    </message>
    <message>
        <source>Export only the clip containing these frames (comma separated); on a take without cuts it is found by detecting around the frames.</source>
        <translation>只导出包含这些帧（用逗号分隔）的运动片段；对没有分割点的运动序列，会在这些帧附近检测以找到该片段。</translation>
    </message>
    <message>
        <source>Project only: export just this take (name, file name or 1-based index).</source>
        <translation>仅用于项目：只导出此运动序列（名称、文件名或从 1 开始的序号）。</translation>
    </message>
    <message>
        <source>Also export clips marked &quot;exclude from export&quot;.</source>
        <translation>同时导出标记为“导出时排除”的运动片段。</translation>
    </message>
    <message>
        <source>export needs exactly one PROJECT_OR_TAKE</source>
        <translation>export 只需要一个 PROJECT_OR_TAKE</translation>
    </message>
    <message>
        <source>export needs --out DIR</source>
        <translation>export 需要 --out DIR</translation>
    </message>
    <message>
        <source>--template must not be empty</source>
        <translation>--template 不能为空</translation>
    </message>
    <message>
        <source>--cuts must be frame numbers separated by commas, not &apos;%1&apos;</source>
        <translation>--cuts 必须是用逗号分隔的帧号，而不是“%1”</translation>
    </message>
    <message>
        <source>--frame must be frame numbers separated by commas, not &apos;%1&apos;</source>
        <translation>--frame 必须是用逗号分隔的帧号，而不是“%1”</translation>
    </message>
    <message>
        <source>--cuts is for a take; a project exports its own cuts</source>
        <translation>--cuts 只用于运动序列；项目会按自身的分割点导出</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>--take is for a project</source>
        <translation>--take 只用于项目</translation>
    </message>
    <message>
        <source>warning: %1: %2; exporting the whole take</source>
        <translation>警告：%1：%2；将导出整个运动序列</translation>
    </message>
    <message>
        <source>--cuts: %1</source>
        <translation>--cuts：%1</translation>
    </message>
    <message>
        <source>--frame needs a single take; use --take</source>
        <translation>--frame 只能用于单个运动序列；请使用 --take</translation>
    </message>
    <message>
        <source>--frame: %1</source>
        <translation>--frame：%1</translation>
    </message>
    <message>
        <source>The project file (.mocapcut).</source>
        <translation>项目文件（.mocapcut）。</translation>
    </message>
    <message>
        <source>detect: only this take (name, file name or 1-based index).</source>
        <translation>detect：只处理此运动序列（名称、文件名或从 1 开始的序号）。</translation>
    </message>
    <message>
        <source>new: replace an existing file.</source>
        <translation>new：替换已有的文件。</translation>
    </message>
    <message>
        <source>project new takes no TAKE arguments; use project add</source>
        <translation>project new 不接受 TAKE 参数；请使用 project add</translation>
    </message>
    <message>
        <source>%1: the file exists; use --force to replace it</source>
        <translation>%1：文件已存在；使用 --force 可替换它</translation>
    </message>
    <message>
        <source>project add needs at least one TAKE</source>
        <translation>project add 至少需要一个 TAKE</translation>
    </message>
    <message>
        <source>%1: already in the project, skipped</source>
        <translation>%1：已在项目中，已跳过</translation>
    </message>
    <message>
        <source>warning: %1: %2</source>
        <translation>警告：%1：%2</translation>
    </message>
    <message numerus="yes">
        <source>%1: %2 frames, %n cut(s)</source>
        <translation>
            <numerusform>%1：%2 帧，%n 个分割点</numerusform>
        </translation>
    </message>
    <message>
        <source>project detect takes no TAKE arguments; use --take</source>
        <translation>project detect 不接受 TAKE 参数；请使用 --take</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n candidate(s), %2 confirmed cut(s) kept</source>
        <translation>
            <numerusform>%1：%n 个候选分割点，保留了 %2 个已确认的分割点</numerusform>
        </translation>
    </message>
    <message>
        <source>project show takes no TAKE arguments</source>
        <translation>project show 不接受 TAKE 参数</translation>
    </message>
    <message>
        <source>Process N takes in parallel (0 = one per core) with a progress line per take on stderr; results stay in input order.</source>
        <translation>并行处理 N 个运动序列（0 = 每个核心一个），每个运动序列在 stderr 上输出一行进度；结果按输入顺序排列。</translation>
    </message>
    <message>
        <source>--jobs must be a whole number from 0 to 256, not &apos;%1&apos;</source>
        <translation>--jobs 必须是 0 到 256 之间的整数，而不是“%1”</translation>
    </message>
    <message>
        <source>Find the stretches of a project (or of take files) most similar to a frame range, by DTW on the bone angles.</source>
        <translation>在项目（或运动序列文件）中查找与某个帧范围最相似的片段，基于骨骼夹角的 DTW。</translation>
    </message>
    <message>
        <source>A .mocapcut project, or one or more .bvh/.amc takes to search.</source>
        <translation>要检索的 .mocapcut 项目，或一个或多个 .bvh/.amc 运动序列。</translation>
    </message>
    <message>
        <source>The take the query range is in: name, file name or 1-based index (default: the first).</source>
        <translation>查询范围所在的运动序列：名称、文件名或从 1 开始的序号（默认：第一个）。</translation>
    </message>
    <message>
        <source>Query frames A to B (0-based, inclusive).</source>
        <translation>查询第 A 帧到第 B 帧（从 0 开始，包含两端）。</translation>
    </message>
    <message>
        <source>Number of matches (default 10).</source>
        <translation>匹配结果的数量（默认 10）。</translation>
    </message>
    <message>
        <source>Print JSON instead of a table.</source>
        <translation>输出 JSON 而不是表格。</translation>
    </message>
    <message>
        <source>similar needs a PROJECT or at least one FILE</source>
        <translation>similar 需要一个 PROJECT 或至少一个 FILE</translation>
    </message>
    <message>
        <source>similar needs --range A:B</source>
        <translation>similar 需要 --range A:B</translation>
    </message>
    <message>
        <source>--range must be A:B with 0 &lt;= A &lt;= B, not &apos;%1&apos;</source>
        <translation>--range 必须是满足 0 &lt;= A &lt;= B 的 A:B，而不是“%1”</translation>
    </message>
    <message>
        <source>--top must be a positive number, not &apos;%1&apos;</source>
        <translation>--top 必须是正数，而不是“%1”</translation>
    </message>
    <message>
        <source>rank  distance  take  frames  clip</source>
        <translation>排名  距离      运动序列  帧范围  运动片段</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) searched in %1 ms</source>
        <translation>
            <numerusform>已检索 %n 个运动序列，用时 %1 毫秒</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %2 frames at %3 fps; method %4 (param %5, cutoff %6 Hz); %n candidate(s)</source>
        <translation>
            <numerusform>%1：%2 帧，%3 fps；检测方法 %4（参数 %5，截止频率 %6 Hz）；%n 个候选分割点</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s) written to %1</source>
        <translation>
            <numerusform>已将 %n 个运动片段写入 %1</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: true cuts and candidates (tolerance ±%2 s)</source>
        <translation>%1：真实分割点与候选分割点（容差 ±%2 秒）</translation>
    </message>
    <message>
        <source>Leave-one-take-out: for each take, choose the sensitivity on the other takes and score it on this one (at --tol, default 0.5 s).</source>
        <translation>留一运动序列交叉验证：对每个运动序列，在其他运动序列上选择灵敏度，再在该运动序列上评分（容差取 --tol，默认 0.5 秒）。</translation>
    </message>
    <message>
        <source>--settings-grid needs --cross-validate</source>
        <translation>--settings-grid 需要与 --cross-validate 一起使用</translation>
    </message>
    <message>
        <source>--plot cannot be combined with --cross-validate</source>
        <translation>--plot 不能与 --cross-validate 同时使用</translation>
    </message>
    <message>
        <source>param %1</source>
        <translation>参数 %1</translation>
    </message>
    <message>
        <source>Leave-one-take-out cross-validation at ±%1 s: for each take, the setting with the best pooled F1 on the other takes is scored on that take.
</source>
        <translation>留一运动序列交叉验证（±%1 秒）：对每个运动序列，用在其他运动序列上合并 F1 最高的设置为该运动序列评分。
</translation>
    </message>
    <message>
        <source>held out</source>
        <translation>留出序列</translation>
    </message>
    <message>
        <source>train F1 %</source>
        <translation>训练 F1 %</translation>
    </message>
    <message>
        <source>ties</source>
        <translation>并列</translation>
    </message>
    <message>
        <source>ties: match/det</source>
        <translation>并列：匹配/检出</translation>
    </message>
    <message>
        <source>first tied setting</source>
        <translation>首个并列设置</translation>
    </message>
    <message>
        <source>  held-out, pooled, ties averaged: P %1 %, R %2 %, F1 %3 %; first tied setting: P %4 %, R %5 %, F1 %6 %
</source>
        <translation>  留出序列合并（并列取平均）：P %1%，R %2%，F1 %3%；首个并列设置：P %4%，R %5%，F1 %6%
</translation>
    </message>
    <message>
        <source>--cross-validate needs at least two annotated takes (use --gt-dir)</source>
        <translation>--cross-validate 至少需要两个有标注的运动序列（请使用 --gt-dir）</translation>
    </message>
    <message numerus="yes">
        <source>%1, %n setting(s) (%2); in-sample at %3: P %4 %, R %5 %, F1 %6 %</source>
        <translation>
            <numerusform>%1，%n 个设置（%2）；样本内（%3）：P %4 %，R %5 %，F1 %6 %</numerusform>
        </translation>
    </message>
    <message>
        <source>internal settings</source>
        <translation>内部设置</translation>
    </message>
    <message>
        <source>sensitivity</source>
        <translation>灵敏度</translation>
    </message>
    <message>
        <source>speed %1 s, window %2 s x%3, min %4 s, penalty %5 s</source>
        <translation>速率 %1 秒，窗口 %2 秒 ×%3，最短 %4 秒，惩罚 %5 秒</translation>
    </message>
    <message>
        <source>With --cross-validate: also choose the change-point detector&apos;s internal settings (512 combinations around the defaults).</source>
        <translation>与 --cross-validate 一起使用：同时选择变点检测器的内部设置（默认值附近的 512 种组合）。</translation>
    </message>
    <message>
        <source>--settings-grid is for the change-point detector (--method changepoint or all)</source>
        <translation>--settings-grid 仅用于变点检测器（--method changepoint 或 all）</translation>
    </message>
    <message>
        <source>Map the feature bones to the joints in this JSON file ({&quot;leftUpperArm&quot;: [&quot;LeftArm&quot;, &quot;LeftForeArm&quot;], ...}) instead of finding them from the joint names.</source>
        <translation>将特征骨骼映射到此 JSON 文件中的关节（{&quot;leftUpperArm&quot;: [&quot;LeftArm&quot;, &quot;LeftForeArm&quot;], ...}），而不是根据关节名称查找。</translation>
    </message>
    <message>
        <source>clip %1-%2: %3 (confidence %4)</source>
        <translation>运动片段 %1-%2：%3（置信度 %4）</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>--method library needs --library PROJECT</source>
        <translation>--method library 需要 --library PROJECT</translation>
    </message>
    <message>
        <source>%1: no curated take (confirmed cuts and labelled clips) to learn from; using the change-point detector</source>
        <translation>%1：没有可供学习的已整理运动序列（已确认的分割点和带标签的运动片段）；改用变点检测器</translation>
    </message>
    <message>
        <source>--method library is evaluated with --cross-validate (each take against a library of the others)</source>
        <translation>--method library 需与 --cross-validate 一起评估（每个运动序列以其余运动序列为库）</translation>
    </message>
    <message>
        <source>import-truth: directory of ground-truth JSON files named after the takes.</source>
        <translation>import-truth：真值标注 JSON 文件所在的文件夹，文件以运动序列命名。</translation>
    </message>
    <message>
        <source>the project has no curated take (confirmed cuts and labelled clips) to learn from; using the change-point detector</source>
        <translation>项目中没有可供学习的已整理运动序列（已确认的分割点和带标签的运动片段）；改用变点检测器</translation>
    </message>
    <message>
        <source>project import-truth takes no TAKE arguments</source>
        <translation>project import-truth 不接受 TAKE 参数</translation>
    </message>
    <message>
        <source>project import-truth needs --gt-dir DIR</source>
        <translation>project import-truth 需要 --gt-dir DIR</translation>
    </message>
    <message>
        <source>%1: no such directory</source>
        <translation>%1：文件夹不存在</translation>
    </message>
    <message>
        <source>%1: does not fit take %2: %3</source>
        <translation>%1：与运动序列 %2 不符：%3</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n confirmed cut(s) and their clip labels from the ground truth</source>
        <translation>
            <numerusform>%1：根据真值标注设置了 %n 个已确认的分割点及其运动片段标签</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 %2  +-0.5 s P %3 R %4 F1 %5 (%6/%7/%8)  +-1.0 s F1 %9  edits %10 (del %11 ins %12 drag %13) vs by hand %14  mean |off| %15 s  labels known %16  unknown left unlabelled %17</source>
        <translation>%1 %2  ±0.5 秒 P %3 R %4 F1 %5 (%6/%7/%8)  ±1.0 秒 F1 %9  编辑 %10 次（删除 %11 插入 %12 拖动 %13），手工 %14 次  平均 |偏移| %15 秒  已知标签准确率 %16  未知动作未标注比例 %17</translation>
    </message>
    <message>
        <source>leave-one-take-out needs at least two annotated takes
</source>
        <translation>留一运动序列交叉验证至少需要两个有标注的运动序列
</translation>
    </message>
    <message>
        <source>pooled</source>
        <translation>合并</translation>
    </message>
    <message>
        <source>Replace clip files that already exist in the output folder (without it, export refuses and writes nothing).</source>
        <translation>替换输出文件夹中已存在的片段文件（不加此选项时，导出会拒绝并且不写入任何文件）。</translation>
    </message>
    <message>
        <source>Print the folder&apos;s manifest as JSON instead of a table (it lists every clip exported into the folder).</source>
        <translation>以 JSON 输出该文件夹的清单而不是表格（清单列出导出到该文件夹的所有运动片段）。</translation>
    </message>
    <message>
        <source>%1 Nothing was written; pass --overwrite to replace them.</source>
        <translation>%1 未写入任何文件；如要替换，请加上 --overwrite。</translation>
    </message>
    <message>
        <source>Which animation of an FBX, glTF or Collada file is the take (0-based, default 0; `info` lists them).</source>
        <translation>FBX、glTF 或 Collada 文件中的哪一个动画作为运动序列（从 0 开始，默认 0；`info` 会列出它们）。</translation>
    </message>
    <message>
        <source>--animation must be an animation number (0, 1, ...), not &apos;%1&apos;</source>
        <translation>--animation 必须是动画编号（0、1、……），而不是“%1”</translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n animation(s); --animation %2 is not one of them</source>
        <translation>
            <numerusform>%1 有 %n 个动画；--animation %2 不在其中</numerusform>
        </translation>
    </message>
    <message>
        <source>Clips with a loop range: ease the loop&apos;s last N frames into its first so it repeats seamlessly (default 0, off).</source>
        <translation>有循环范围的运动片段：把循环的最后 N 帧平滑过渡到第一帧，使其无缝重复（默认 0，关闭）。</translation>
    </message>
    <message>
        <source>--seam-blend must be a number of frames, 0 or more, not &apos;%1&apos;</source>
        <translation>--seam-blend 必须是不小于 0 的帧数，而不是“%1”</translation>
    </message>
    <message>
        <source>Find the whole number of cycles inside a clip whose seam (last frame to first frame) is smoothest.</source>
        <translation>在运动片段中找出接缝（最后一帧接回第一帧）最平滑的整数个周期。</translation>
    </message>
    <message>
        <source>Project only: the take the clip is in (name, file name or 1-based index; default the first).</source>
        <translation>仅用于项目：运动片段所在的运动序列（名称、文件名或从 1 开始的序号；默认第一个）。</translation>
    </message>
    <message>
        <source>The clip to loop (1-based, as the clip list numbers them).</source>
        <translation>要做成循环的运动片段（从 1 开始，与运动片段列表中的编号一致）。</translation>
    </message>
    <message>
        <source>Instead of --clip: loop inside frames A to B (0-based, inclusive).</source>
        <translation>代替 --clip：在第 A 帧到第 B 帧（从 0 开始，含两端）之内寻找循环。</translation>
    </message>
    <message>
        <source>Whole cycles the loop spans (default: the longest loop whose seam is nearly the smoothest).</source>
        <translation>循环包含的整周期数（默认：接缝接近最平滑的循环中最长的一个）。</translation>
    </message>
    <message>
        <source>Also measure the seam after easing the loop&apos;s last N frames into its first (as export&apos;s seam blend does).</source>
        <translation>同时测量把循环的最后 N 帧平滑过渡到第一帧之后的接缝（与导出时的接缝混合相同）。</translation>
    </message>
    <message>
        <source>Also report the smallest seam jump of any loop of at least 0.3 s inside the range (every start and length; slow, for evaluation).</source>
        <translation>同时报告该范围内任意不短于 0.3 秒的循环所能达到的最小接缝跳变（遍历所有起点和长度；较慢，用于评估）。</translation>
    </message>
    <message>
        <source>Print JSON instead of text.</source>
        <translation>输出 JSON 而不是文本。</translation>
    </message>
    <message>
        <source>loop needs exactly one TAKE_OR_PROJECT</source>
        <translation>loop 需要且只需要一个 TAKE_OR_PROJECT</translation>
    </message>
    <message>
        <source>loop needs either --clip N or --range A:B</source>
        <translation>loop 需要 --clip N 或 --range A:B 之一</translation>
    </message>
    <message>
        <source>--clip must be a clip number from 1, not &apos;%1&apos;</source>
        <translation>--clip 必须是从 1 开始的运动片段编号，而不是“%1”</translation>
    </message>
    <message>
        <source>--range must be A:B with 0 &lt;= A &lt; B, not &apos;%1&apos;</source>
        <translation>--range 必须是满足 0 &lt;= A &lt; B 的 A:B，而不是“%1”</translation>
    </message>
    <message>
        <source>--cycles must be a positive number, not &apos;%1&apos;</source>
        <translation>--cycles 必须是正数，而不是“%1”</translation>
    </message>
    <message>
        <source>--blend must be a positive number of frames, not &apos;%1&apos;</source>
        <translation>--blend 必须是正的帧数，而不是“%1”</translation>
    </message>
    <message numerus="yes">
        <source>%1: there is no clip %2; take &apos;%3&apos; has %n clip(s)</source>
        <translation>
            <numerusform>%1：没有运动片段 %2；运动序列“%3”共有 %n 个运动片段</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: frames %2-%3 are not inside the take (0-%4)</source>
        <translation>%1：第 %2-%3 帧不在运动序列范围内（0-%4）</translation>
    </message>
    <message>
        <source>%1: the project has no takes</source>
        <translation>%1：项目中没有运动序列</translation>
    </message>
    <message>
        <source>%1: the project has no take &apos;%2&apos;</source>
        <translation>%1：项目中没有运动序列“%2”</translation>
    </message>
    <message numerus="yes">
        <source>loop: frames %1-%2 (%3 frames, %n cycle(s))</source>
        <translation>
            <numerusform>循环：第 %1-%2 帧（%3 帧，%n 个周期）</numerusform>
        </translation>
    </message>
    <message>
        <source>seam jump: %1x the median frame-to-frame change (the clip as cut: %2x)</source>
        <translation>接缝跳变：帧间变化中位数的 %1 倍（按原样分割的运动片段：%2 倍）</translation>
    </message>
    <message numerus="yes">
        <source>with a %n-frame seam blend: %1x (largest step in the blend %2x)</source>
        <translation>
            <numerusform>使用 %n 帧接缝混合后：%1 倍（混合区间内最大的帧间变化为 %2 倍）</numerusform>
        </translation>
    </message>
    <message>
        <source>Where the feature cache lives: &apos;project&apos; (PROJECT.mocapcut-cache next to the project, the default) or &apos;user&apos; (the user&apos;s cache folder).</source>
        <translation>特征缓存的位置：“project”（项目旁的 PROJECT.mocapcut-cache，默认）或“user”（用户的缓存文件夹）。</translation>
    </message>
    <message>
        <source>Analyse N takes in parallel when their feature cache is missing or stale (0 = one per core, the default).</source>
        <translation>特征缓存缺失或过期时，并行分析 N 个运动序列（0 = 每个核心一个，默认）。</translation>
    </message>
    <message>
        <source>--cache-location must be &apos;project&apos; or &apos;user&apos;, not &apos;%1&apos;</source>
        <translation>--cache-location 必须是“project”或“user”，而不是“%1”</translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation>提示：%1</translation>
    </message>
    <message numerus="yes">
        <source>analysing %n take(s) without a feature cache (%1 at a time)</source>
        <translation>
            <numerusform>正在分析 %n 个没有特征缓存的运动序列（每次 %1 个）</numerusform>
        </translation>
    </message>
    <message>
        <source>no bone-angle features</source>
        <translation>没有骨骼夹角特征</translation>
    </message>
    <message>
        <source>cache: analyse every take again, ignoring the existing cache.</source>
        <translation>cache：忽略现有缓存，重新分析每个运动序列。</translation>
    </message>
    <message>
        <source>project cache takes no TAKE arguments</source>
        <translation>project cache 不接受 TAKE 参数</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n take(s), %2 with a feature cache, %3 missing, in %4</source>
        <translation>
            <numerusform>%1：%n 个运动序列，%2 个有特征缓存，%3 个缺失，缓存位于 %4</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 is open in MocapCut; close it there first (the file was not changed)</source>
        <translation>%1 已在 MocapCut 中打开；请先在那里关闭它（文件未更改）</translation>
    </message>
    <message>
        <source>%1 is open in MocapCut (%2); close it there first (the file was not changed)</source>
        <translation>%1 已在 MocapCut 中打开（%2）；请先在那里关闭它（文件未更改）</translation>
    </message>
    <message>
        <source>project stats takes no TAKE arguments</source>
        <translation>project stats 不接受 TAKE 参数</translation>
    </message>
    <message>
        <source>take</source>
        <translation>运动序列</translation>
    </message>
    <message>
        <source>proposed</source>
        <translation>提议</translation>
    </message>
    <message>
        <source>curated</source>
        <translation>已整理</translation>
    </message>
    <message>
        <source>kept</source>
        <translation>保留</translation>
    </message>
    <message>
        <source>moved</source>
        <translation>移动</translation>
    </message>
    <message>
        <source>deleted</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>inserted</source>
        <translation>插入</translation>
    </message>
    <message>
        <source>labels</source>
        <translation>标签</translation>
    </message>
    <message numerus="yes">
        <source>%n take(s)</source>
        <translation>
            <numerusform>%n 个运动序列</numerusform>
        </translation>
    </message>
    <message>
        <source>kept: proposed cuts within 0.5 s of a curated cut; moved: of those, more than 0.1 s away; edits = deleted + inserted + moved; by hand = the curated cuts; labels: accepted / proposed.</source>
        <translation>保留：与已整理分割点相距 0.5 秒以内的提议分割点；移动：其中相距超过 0.1 秒的；编辑 = 删除 + 插入 + 移动；手工 = 已整理的分割点数；标签：接受数 / 提议数。</translation>
    </message>
    <message numerus="yes">
        <source>Not curated yet, so not scored (%n take(s)): %1</source>
        <translation>
            <numerusform>尚未整理，因此未评分（%n 个运动序列）：%1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) without a recorded proposal (added without detection, or by an older MocapCut).</source>
        <translation>
            <numerusform>%n 个运动序列没有记录的提议（添加时未检测，或由旧版 MocapCut 添加）。</numerusform>
        </translation>
    </message>
    <message>
        <source>Detector to use: %1 (default %2; with --library, the one the project&apos;s curated takes favour).</source>
        <translation>使用的检测方法：%1（默认 %2；指定 --library 时，使用项目中已整理的运动序列更适合的检测方法）。</translation>
    </message>
    <message>
        <source>  library: unknown above %1 (own exercises %2 apart); cuts %3; clips %4</source>
        <translation>  学习检测：距离高于 %1 为未知（本人各动作相距 %2）；分割点 %3；运动片段 %4</translation>
    </message>
    <message>
        <source>The project whose curated takes (confirmed cuts, labelled clips) the proposals learn from: with --method library, or without --method to use the detector they favour.</source>
        <translation>提议从中学习的项目，其已整理的运动序列（已确认的分割点、带标签的运动片段）：与 --method library 一起使用，或不指定 --method 以使用它们更适合的检测方法。</translation>
    </message>
    <message>
        <source>Export clips as separate BVH, glTF or FBX files with a JSON and CSV manifest.</source>
        <translation>将运动片段导出为单独的 BVH、glTF 或 FBX 文件，并附带 JSON 和 CSV 清单。</translation>
    </message>
    <message>
        <source>File format of the clips: bvh, glb (binary glTF 2.0; gltf means the same) or fbx (binary FBX 7.4). Default bvh.</source>
        <translation>运动片段的文件格式：bvh、glb（二进制 glTF 2.0；也可写作 gltf）或 fbx（二进制 FBX 7.4）。默认为 bvh。</translation>
    </message>
    <message>
        <source>With --format glb or fbx: one file per take, each clip a named animation in it.</source>
        <translation>配合 --format glb 或 fbx 使用：每个运动序列一个文件，每个运动片段是其中一个命名的动画。</translation>
    </message>
    <message>
        <source>--one-file needs --format glb or fbx</source>
        <translation>--one-file 需要配合 --format glb 或 fbx 使用</translation>
    </message>
    <message>
        <source>Project only: export just the clips with this label, from every take (or --take&apos;s); case is ignored. A clip marked &quot;exclude from export&quot; is exported too when it has the label.</source>
        <translation>仅用于项目：只导出带此标签的片段，来自所有运动序列（或 --take 指定的运动序列）；不区分大小写。带该标签且标为“导出时排除”的片段也会导出。</translation>
    </message>
    <message>
        <source>--label is for a project</source>
        <translation>--label 用于项目</translation>
    </message>
    <message>
        <source>--frame and --label each choose the clips: give one of them</source>
        <translation>--frame 和 --label 都用于选择片段：只能给出其中一个</translation>
    </message>
    <message>
        <source>the project has no clip labelled &apos;%1&apos;</source>
        <translation>项目中没有标签为“%1”的片段</translation>
    </message>
    <message>
        <source>Create and segment a project (library of takes): new, add, detect, show, clips, import-truth, cache, stats.</source>
        <translation>创建并分割项目（运动序列库）：new、add、detect、show、clips、import-truth、cache、stats。</translation>
    </message>
    <message>
        <source>stats, clips: print JSON instead of a table.</source>
        <translation>stats、clips：输出 JSON 而不是表格。</translation>
    </message>
    <message>
        <source>clips: only the clips with this label (case is ignored).</source>
        <translation>clips：只列出带此标签的片段（不区分大小写）。</translation>
    </message>
    <message>
        <source>project needs an action (new, add, detect, show, clips, import-truth, cache, stats) and a PROJECT file</source>
        <translation>project 需要一个操作（new、add、detect、show、clips、import-truth、cache、stats）和一个 PROJECT 文件</translation>
    </message>
    <message>
        <source>unknown project action &apos;%1&apos;; use new, add, detect, show, clips, import-truth, cache or stats</source>
        <translation>未知的项目操作“%1”；请使用 new、add、detect、show、clips、import-truth、cache 或 stats</translation>
    </message>
    <message>
        <source>project clips takes no TAKE arguments; use --label</source>
        <translation>project clips 不接受 TAKE 参数；请使用 --label</translation>
    </message>
    <message>
        <source>clip</source>
        <translation>片段</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>帧范围</translation>
    </message>
    <message>
        <source>length</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>loop</source>
        <translation>循环</translation>
    </message>
    <message>
        <source>excluded</source>
        <translation>排除</translation>
    </message>
    <message>
        <source>label</source>
        <translation>标签</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message numerus="yes">
        <source>%n labelled clip(s) in %1</source>
        <translation>
            <numerusform>%1中共有 %n 个已标注的片段</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s) labelled “%1” in %2</source>
        <translation>
            <numerusform>%2中共有 %n 个标签为“%1”的片段</numerusform>
        </translation>
    </message>
    <message>
        <source>show: only the takes the editor&apos;s take filter shows for TEXT (every word matches the name, the source path or a clip label, or is a state: curated, uncurated, proposed, missing, changed).</source>
        <translation>show：只列出编辑器的运动序列筛选对 TEXT 显示的运动序列（每个词语须匹配名称、源文件路径或运动片段标签，或为状态：curated、uncurated、proposed、missing、changed）。</translation>
    </message>
    <message>
        <source>One or more takes (%1) or folders of them. A file that cannot be read is reported on stderr and skipped (exit code 2).</source>
        <translation>一个或多个运动序列（%1）或包含它们的文件夹。无法读取的文件会在 stderr 上报告并跳过（退出码 2）。</translation>
    </message>
    <message>
        <source>no takes (%1) found in %2</source>
        <translation>在 %2 中没有找到运动序列（%1）</translation>
    </message>
    <message>
        <source>A project (.mocapcut): its clips as segmented. A take (%1): cut at --cuts, or at the detector&apos;s candidates.</source>
        <translation>项目（.mocapcut）：按已有分割导出其运动片段。运动序列（%1）：在 --cuts 处分割，或在检测器的候选点处分割。</translation>
    </message>
    <message>
        <source>--format must be one of %1, not &apos;%2&apos;</source>
        <translation>--format 必须是 %1 之一，而不是“%2”</translation>
    </message>
    <message>
        <source>A take: %1.</source>
        <translation>一个运动序列：%1。</translation>
    </message>
    <message>
        <source>A take: %1 (the .asf of an .amc is found beside it).</source>
        <translation>一个运动序列：%1（.amc 的 .asf 文件应位于同一文件夹）。</translation>
    </message>
    <message>
        <source>A project (.mocapcut): its clips as segmented. A take (%1): its clips as the detector cuts them.</source>
        <translation>项目（.mocapcut）：使用其已分割的运动片段。运动序列（%1）：使用检测器分割出的运动片段。</translation>
    </message>
    <message>
        <source>Inspect motion-capture takes (%1), detect cut candidates and dump bone-angle features.</source>
        <translation>查看动作捕捉运动序列（%1），检测候选分割点，并导出骨骼夹角特征。</translation>
    </message>
    <message>
        <source>The command to run (listed under Commands above).</source>
        <translation>要运行的命令（见上方“命令”列表）。</translation>
    </message>
    <message numerus="yes">
        <source>hint: move the missing file(s) back, or give the take(s) their new place: &quot;source&quot; in the project file, or Take ▸ Locate Source File… in the editor (%n take(s) without a source file)</source>
        <translation>
            <numerusform>提示：把缺失的文件移回原处，或告诉运动序列文件的新位置：修改项目文件中的 &quot;source&quot;，或在编辑器中使用“运动序列 ▸ 定位源文件…”（%n 个运动序列没有源文件）</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: skipped: its source file is missing</source>
        <translation>%1：已跳过：源文件缺失</translation>
    </message>
    <message>
        <source>max</source>
        <comment>detect table: a maximum of the signal</comment>
        <translation>极大</translation>
    </message>
    <message>
        <source>min</source>
        <comment>detect table: a minimum of the signal</comment>
        <translation>极小</translation>
    </message>
    <message>
        <source>score</source>
        <comment>detect table: a cut scored by a detector</comment>
        <translation>得分</translation>
    </message>
    <message>
        <source>skipped: its source file is missing</source>
        <translation>已跳过：源文件缺失</translation>
    </message>
    <message numerus="yes">
        <source>choosing the detector: %n curated take(s) each held out from the others…</source>
        <translation>
            <numerusform>正在选择检测器：%n 个已整理的运动序列逐一留出，用其余序列检验……</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: no take in this folder or below it (MocapCut reads %2 files)</source>
        <translation>%1：此文件夹及其子文件夹中没有运动序列（MocapCut 读取 %2 文件）</translation>
    </message>
    <message numerus="yes">
        <source>%1 … and %n more (--json lists them all)</source>
        <translation>
            <numerusform>%1……以及另外 %n 个（--json 列出全部）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 … and %n more</source>
        <translation>
            <numerusform>%1……以及另外 %n 个</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>note: %n file(s) in %1 match no take of the project (a file is named after its take&apos;s file) and were skipped: %2</source>
        <translation>
            <numerusform>注意：%1 中有 %n 个文件与项目中的任何运动序列都不对应（文件按其运动序列的文件命名），已跳过：%2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take file(s) below the folders given already in the project, skipped</source>
        <translation>
            <numerusform>所给文件夹下有 %n 个运动序列文件已在项目中，已跳过</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>warning: the source files of %n take(s) are missing, their clips were not exported: %1</source>
        <translation>
            <numerusform>警告：%n 个运动序列的源文件缺失，未导出其运动片段：%1</numerusform>
        </translation>
    </message>
    <message>
        <source>add: do not detect candidates; import-truth: do not propose the other takes again.</source>
        <translation>add：不检测候选分割点；import-truth：不重新提议其他运动序列。</translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) not curated yet proposed again, learned from %1:</source>
        <translation>
            <numerusform>重新提议了 %n 个尚未整理的运动序列，学习自 %1：</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n curated take(s)</source>
        <translation>
            <numerusform>%n 个已整理的运动序列</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n labelled clip(s)</source>
        <translation>
            <numerusform>%n 个带标签的运动片段</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n suggested label(s)</source>
        <translation>
            <numerusform>%n 个建议标签</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n candidate(s), %2</source>
        <translation>
            <numerusform>%1：%n 个候选分割点，%2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>note: no curated take is of the performer of %n take(s) (by the bone lengths): %1; their labels come from other people&apos;s takes: check them, whatever their confidence</source>
        <translation>
            <numerusform>注意：已整理的运动序列中没有这 %n 个运动序列的表演者（按骨骼长度判断）：%1；它们的标签来自其他人的运动序列：无论置信度如何，都请检查。</numerusform>
        </translation>
    </message>
    <message>
        <source>new PROJECT: create an empty project file.
add PROJECT TAKE...: add takes (a folder: every take below it), proposed by the project&apos;s detector (learned from its curated takes once it has one, else the change points; --method chooses another, --no-detect none).
detect PROJECT: replace candidates with a new detection run, keeping confirmed cuts.
show PROJECT [--filter TEXT]: print a JSON summary of takes, cuts and clips.
clips PROJECT [--label L] [--json]: every clip labelled L across the takes (every labelled clip without --label): take, frames, length, loop.
import-truth PROJECT --gt-dir DIR: confirmed cuts and clip labels from ground truth, as if curated by hand; as in the editor, the takes not curated that the library proposed, or whose change-point candidates nobody confirmed or labelled, are then proposed again from the curated ones (--no-detect keeps what they have).
cache PROJECT [--rebuild]: build the feature cache of every take (show, similar and detect read it instead of the takes).
stats PROJECT [--json]: how the proposals did on the curated takes: cuts kept, moved, deleted, inserted, labels accepted.</source>
        <translation>new PROJECT：创建空的项目文件。
add PROJECT TAKE...：添加运动序列（给出文件夹时添加其下所有运动序列），由项目的检测器提出分割点（项目有已整理的运动序列后从中学习，否则用变点检测；--method 选择其他检测器，--no-detect 不检测）。
detect PROJECT：用新的检测结果替换候选分割点，保留已确认的分割点。
show PROJECT [--filter TEXT]：输出运动序列、分割点和运动片段的 JSON 摘要。
clips PROJECT [--label L] [--json]：所有运动序列中标签为 L 的片段（不带 --label 时为所有已标注的片段）：运动序列、帧范围、时长、循环。
import-truth PROJECT --gt-dir DIR：从真值得到已确认的分割点和运动片段标签，如同手工整理；与编辑器相同，尚未整理、由本项目学习提议的运动序列，或变点候选无人确认也无人标注的运动序列，随后按已整理的运动序列重新提议（--no-detect 保留它们现有的提议）。
cache PROJECT [--rebuild]：为每个运动序列建立特征缓存（show、similar 和 detect 读取缓存而不读取运动序列）。
stats PROJECT [--json]：提议在已整理运动序列上的表现：保留、移动、删除、插入的分割点，接受的标签。</translation>
    </message>
    <message>
        <source>project import-truth takes the ground-truth folder as an option: --gt-dir %1</source>
        <translation>project import-truth 的真值文件夹需用选项给出：--gt-dir %1</translation>
    </message>
    <message>
        <source>export takes the output folder as an option: --out %1</source>
        <translation>export 的输出文件夹需用选项给出：--out %1</translation>
    </message>
    <message>
        <source>a folder</source>
        <translation>文件夹</translation>
    </message>
    <message>
        <source>a take</source>
        <translation>运动序列</translation>
    </message>
    <message>
        <source>project add needs at least one TAKE (--gt-dir is for project import-truth)</source>
        <translation>project add 至少需要一个 TAKE（--gt-dir 用于 project import-truth）</translation>
    </message>
    <message>
        <source>%1: no ground truth file matches a take of the project (a file is named after its take&apos;s file: 13_29.json for 13_29.bvh); nothing was imported</source>
        <translation>%1：没有与项目中运动序列对应的真值文件（文件按其运动序列的文件命名：13_29.bvh 对应 13_29.json）；未导入任何内容</translation>
    </message>
    <message>
        <source>&lt;command&gt; [options]</source>
        <comment>the usage line after the program&apos;s name, as Qt&apos;s own &quot;[options]&quot;</comment>
        <translation>&lt;命令&gt; [选项]</translation>
    </message>
    <message>
        <source>%1 is %2, not a project: the project file (.mocapcut) comes first, as in %3</source>
        <translation>%1 是%2，不是项目：项目文件（.mocapcut）要写在前面，如 %3</translation>
    </message>
</context>
<context>
    <name>ClipExporter</name>
    <message>
        <source>Cannot create the folder %1.</source>
        <translation>无法创建文件夹 %1。</translation>
    </message>
    <message>
        <source>The take %1 has no motion loaded (is its source missing?).</source>
        <translation>运动序列 %1 没有加载运动数据（源文件是否缺失？）。</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message numerus="yes">
        <source>The folder %1 already holds %n file(s) this export would replace, such as %2.</source>
        <translation>
            <numerusform>文件夹 %1 中已有 %n 个本次导出会替换的文件，例如 %2。</numerusform>
        </translation>
    </message>
    <message>
        <source>Frames %1 to %2 are not inside the take %3 (0 to %4).</source>
        <translation>第 %1 帧到第 %2 帧不在运动序列 %3 的范围内（0 到 %4）。</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <source>The source of %1 is missing (%2); nothing was exported.</source>
        <translation>%1 的源文件缺失（%2）；未导出任何内容。</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>%1 is a file, not a folder: clips are exported into a folder.</source>
        <translation>%1 是文件，不是文件夹：运动片段会导出到文件夹中。</translation>
    </message>
</context>
<context>
    <name>ClipPicker</name>
    <message>
        <source>No frame selected.</source>
        <translation>未选择帧。</translation>
    </message>
    <message>
        <source>Frame %1 is outside the take (0 to %2).</source>
        <translation>第 %1 帧超出了运动序列范围（0 到 %2）。</translation>
    </message>
    <message>
        <source>Unknown detection method “%1”.</source>
        <translation>未知的检测方法“%1”。</translation>
    </message>
</context>
<context>
    <name>Commands</name>
    <message numerus="yes">
        <source>Detect cuts (%n candidate(s))</source>
        <translation>
            <numerusform>检测分割点（%n 个候选分割点）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Confirm %n cut(s)</source>
        <translation>
            <numerusform>确认 %n 个分割点</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Mark %n cut(s) as candidates</source>
        <translation>
            <numerusform>将 %n 个分割点设为候选</numerusform>
        </translation>
    </message>
    <message>
        <source>Insert cut at frame %1</source>
        <translation>在第 %1 帧插入分割点</translation>
    </message>
    <message>
        <source>Move cut from frame %1 to %2</source>
        <translation>将分割点从第 %1 帧移到第 %2 帧</translation>
    </message>
    <message>
        <source>Remove cut at frame %1</source>
        <translation>删除第 %1 帧的分割点</translation>
    </message>
    <message numerus="yes">
        <source>Remove %n cut(s) between frames %1 and %2</source>
        <translation>
            <numerusform>删除第 %1 帧到第 %2 帧之间的 %n 个分割点</numerusform>
        </translation>
    </message>
    <message>
        <source>Exclude clip %1 from export</source>
        <translation>导出时排除运动片段 %1</translation>
    </message>
    <message>
        <source>Include clip %1 in export</source>
        <translation>导出时包含运动片段 %1</translation>
    </message>
    <message>
        <source>Clear label of clip %1</source>
        <translation>清除运动片段 %1 的标签</translation>
    </message>
    <message>
        <source>Label clip %1 “%2”</source>
        <translation>将运动片段 %1 的标签设为“%2”</translation>
    </message>
    <message>
        <source>Change detection parameters</source>
        <translation>更改检测参数</translation>
    </message>
    <message>
        <source>Split clip %1 at frame %2</source>
        <translation>在第 %2 帧拆分运动片段 %1</translation>
    </message>
    <message numerus="yes">
        <source>Label %n clip(s) as &quot;%1&quot;</source>
        <translation>
            <numerusform>将 %n 个运动片段的标签设为“%1”</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Accept %n suggested label(s)</source>
        <translation>
            <numerusform>接受 %n 个建议的标签</numerusform>
        </translation>
    </message>
    <message>
        <source>Restore rejected cut at frame %1</source>
        <translation>恢复第 %1 帧被拒绝的分割点</translation>
    </message>
    <message>
        <source>Map bones by hand</source>
        <translation>手动映射骨骼</translation>
    </message>
    <message>
        <source>Map bones automatically</source>
        <translation>自动映射骨骼</translation>
    </message>
    <message numerus="yes">
        <source>Learn from this project (%n candidate(s))</source>
        <translation>
            <numerusform>从本项目学习（%n 个候选分割点）</numerusform>
        </translation>
    </message>
    <message>
        <source>Curate %1 from its ground truth</source>
        <translation>根据真值整理 %1</translation>
    </message>
    <message>
        <source>Loop clip %1 over frames %2-%3</source>
        <translation>将运动片段 %1 的循环设为第 %2-%3 帧</translation>
    </message>
    <message>
        <source>Clear the loop of clip %1</source>
        <translation>清除运动片段 %1 的循环</translation>
    </message>
    <message>
        <source>Dismiss suggested label “%1”</source>
        <translation>忽略建议标签“%1”</translation>
    </message>
    <message>
        <source>Accept suggested label “%1” for clip %2</source>
        <translation>接受运动片段 %2 的建议标签“%1”</translation>
    </message>
</context>
<context>
    <name>CutList</name>
    <message>
        <source>The take is too short to cut.</source>
        <translation>运动序列太短，无法分割。</translation>
    </message>
    <message>
        <source>Frame %1 is outside the take (cuts go from frame 1 to %2).</source>
        <translation>第 %1 帧超出了运动序列范围（分割点可在第 1 帧到第 %2 帧之间）。</translation>
    </message>
    <message>
        <source>There is already a cut at frame %1.</source>
        <translation>第 %1 帧已有分割点。</translation>
    </message>
    <message>
        <source>There is no cut at frame %1.</source>
        <translation>第 %1 帧没有分割点。</translation>
    </message>
    <message>
        <source>A cut cannot pass the cut at frame %1.</source>
        <translation>分割点不能越过第 %1 帧的分割点。</translation>
    </message>
    <message numerus="yes">
        <source>There is no clip %1 (the take has %n clip(s)).</source>
        <translation>
            <numerusform>没有运动片段 %1（该运动序列共有 %n 个运动片段）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>A clip keeps at least %n frame(s) (the detection&apos;s minimum clip): the cut can go as far as frame %1.</source>
        <translation>
            <numerusform>每个片段至少保留 %n 帧（检测的最短片段）：此分割点最远只能移到第 %1 帧。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>A clip keeps at least %n frame(s) (the detection&apos;s minimum clip): the cut at frame %1 cannot move that way.</source>
        <translation>
            <numerusform>每个片段至少保留 %n 帧（检测的最短片段）：第 %1 帧的分割点不能再往这个方向移动。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Detector</name>
    <message>
        <source>%1 at %2 s; score %3</source>
        <translation>%2 秒处的%1；得分 %3</translation>
    </message>
    <message>
        <source>maximum</source>
        <translation>极大值</translation>
    </message>
    <message>
        <source>minimum</source>
        <translation>极小值</translation>
    </message>
    <message>
        <source>%1; swing left %2 rad, right %3 rad, ratio %4 ≤ %5</source>
        <translation>%1；左侧振幅 %2 rad，右侧振幅 %3 rad，振幅比 %4 ≤ %5</translation>
    </message>
    <message>
        <source>Swing ratio (Xiao et al. 2008)</source>
        <translation>振幅比（Xiao 等，2008）</translation>
    </message>
    <message>
        <source>Kernel change points (bone angles)</source>
        <translation>核变点检测（骨骼夹角）</translation>
    </message>
    <message>
        <source>PPCA (Barbič et al. 2004)</source>
        <translation>PPCA（Barbič 等，2004）</translation>
    </message>
    <message>
        <source>movement changes at %1 s: pose distributions before and after differ by MMD² %2; the cut saves %3× the penalty (%4 s)</source>
        <translation>%1 秒处运动发生变化：前后姿态分布的 MMD² 差异为 %2；该分割点节省的代价是惩罚项的 %3 倍（%4 秒）</translation>
    </message>
    <message>
        <source>PPCA at %1 s: the next frames fit the model of the clip so far badly; Mahalanobis distance rose %2 over its valley (%3× the required rise)</source>
        <translation>%1 秒处的 PPCA：后续帧与当前运动片段的模型拟合较差；马氏距离比其谷值上升了 %2（为所需升幅的 %3 倍）</translation>
    </message>
    <message>
        <source>PCA-SVD at %1 s: the projection error of the clip&apos;s low-dimensional fit grows faster than before, %2 standard deviations above its mean rate (a cut needs %3)</source>
        <translation>PCA-SVD 于 %1 秒：运动片段低维拟合的投影误差增长加快，比其平均增长率高 %2 个标准差（分割需要 %3）</translation>
    </message>
    <message>
        <source>PCA-SVD (Barbič et al. 2004)</source>
        <translation>PCA-SVD（Barbič 等，2004）</translation>
    </message>
    <message>
        <source>Learned from this project</source>
        <translation>从本项目学习</translation>
    </message>
    <message>
        <source>&amp;Sensitivity</source>
        <translation>灵敏度(&amp;S)</translation>
    </message>
    <message>
        <source>Higher proposes more cuts, lower fewer (0.5 is the evaluated default): it scales the change-point penalty, PPCA&apos;s peak rise and PCA-SVD&apos;s threshold</source>
        <translation>越高提出的分割点越多，越低越少（0.5 为经过评估的默认值）：它缩放变点检测的惩罚、PPCA 的峰值升幅和 PCA-SVD 的阈值</translation>
    </message>
    <message>
        <source>Cuts and labels learned from the takes of this project you curated (confirmed cuts and labelled clips)</source>
        <translation>从你在本项目中整理过的运动序列（已确认的分割点和已标注的运动片段）学习分割点和标签</translation>
    </message>
    <message>
        <source>Not used: the library learns where to cut from the curated takes</source>
        <translation>不使用：从已整理的运动序列中学习在何处分割</translation>
    </message>
    <message>
        <source>&amp;Jump</source>
        <translation>跳变参数(&amp;J)</translation>
    </message>
    <message>
        <source>The paper&apos;s jump parameter: an extremum becomes a candidate when its smaller swing is at most this fraction of the larger one (0.5 works best)</source>
        <translation>论文中的信号跳变检测参数：当极值点较小一侧的振幅不超过较大一侧振幅的这一比例时，该极值点成为候选分割点（取 0.5 效果最好）</translation>
    </message>
    <message>
        <source>learned from this project at %1 s: the movement changes here, or the curated takes&apos; exercises do; the clip it starts matches its label with confidence %2 %</source>
        <translation>于 %1 秒从本项目学习：运动在此发生变化，或已整理运动序列中的练习在此变换；由此开始的运动片段与其标签匹配的置信度为 %2%</translation>
    </message>
    <message>
        <source>learned from this project at %1 s: the movement changes here (the cut saves %2× the change points&apos; penalty); the clip it starts is unlike the curated takes&apos; exercises, so it has no label</source>
        <translation>于 %1 秒从本项目学习：运动在此发生变化（此分割点节省了变化点惩罚的 %2 倍）；由此开始的运动片段与已整理运动序列中的练习都不相像，因此没有标签</translation>
    </message>
    <message>
        <source>learned from this project at %1 s; the clip it starts is unlike the curated takes&apos; exercises, so it has no label</source>
        <translation>于 %1 秒从本项目学习；由此开始的运动片段与已整理运动序列中的练习都不相像，因此没有标签</translation>
    </message>
</context>
<context>
    <name>DetectorChooser</name>
    <message>
        <source>Learned from this project (too few curated takes to compare the detectors on yet).</source>
        <translation>从本项目学习（已整理的运动序列太少，尚无法比较检测方法）。</translation>
    </message>
    <message>
        <source>Change points: no curated take to learn from yet.</source>
        <translation>变点检测：还没有可供学习的已整理运动序列。</translation>
    </message>
    <message numerus="yes">
        <source>Learned from this project: %1 edits per take vs %2 for change points, on %n curated take(s).</source>
        <translation>
            <numerusform>从本项目学习：每个运动序列 %1 次编辑，变点检测为 %2 次，基于 %n 个已整理的运动序列。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Change points (sensitivity %1): %2 edits per take vs %3 learned from this project, on %n curated take(s).</source>
        <translation>
            <numerusform>变点检测（灵敏度 %1）：每个运动序列 %2 次编辑，从本项目学习为 %3 次，基于 %n 个已整理的运动序列。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Evaluation</name>
    <message>
        <source>not valid JSON: %1 (offset %2)</source>
        <translation>不是有效的 JSON：%1（偏移量 %2）</translation>
    </message>
    <message>
        <source>ground truth must be a JSON object</source>
        <translation>真值标注必须是 JSON 对象</translation>
    </message>
    <message>
        <source>ground truth needs a positive &quot;fps&quot; or &quot;frameTime&quot;</source>
        <translation>真值标注需要正的“fps”或“frameTime”</translation>
    </message>
    <message>
        <source>ground truth has no &quot;cuts&quot; array</source>
        <translation>真值标注中没有“cuts”数组</translation>
    </message>
    <message>
        <source>cut %1 is not a frame number</source>
        <translation>分割点 %1 不是帧号</translation>
    </message>
    <message>
        <source>cut window %1 needs integer &quot;cut&quot;, &quot;window_first&quot; &lt;= &quot;window_last&quot;</source>
        <translation>分割窗口 %1 需要整数“cut”，且“window_first” &lt;= “window_last”</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1：无法打开：%2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>segment %1 needs integer &quot;start&quot; and &quot;end&quot;</source>
        <translation>片段 %1 需要整数“start”和“end”</translation>
    </message>
    <message>
        <source>it has no labelled &quot;segments&quot;</source>
        <translation>其中没有带标签的“segments”</translation>
    </message>
    <message>
        <source>segment %1 has no label</source>
        <translation>片段 %1 没有标签</translation>
    </message>
    <message>
        <source>segment %1 has start %2 and end %3</source>
        <translation>片段 %1 的起点为 %2、终点为 %3</translation>
    </message>
    <message>
        <source>segment %1 ends at frame %2, beyond the take&apos;s %3 frames</source>
        <translation>片段 %1 结束于第 %2 帧，超出了运动序列的 %3 帧</translation>
    </message>
    <message>
        <source>segment %1 starts at frame %2, before the previous segment ends (%3): segments must be sorted and not overlap</source>
        <translation>片段 %1 从第 %2 帧开始，早于上一片段的结束（%3）：片段必须按顺序排列且不重叠</translation>
    </message>
    <message>
        <source>cut %1 lies beyond the take&apos;s %2 frames</source>
        <translation>分割点 %1 超出了运动序列的 %2 帧</translation>
    </message>
    <message>
        <source>the curated cuts are for %1 frames, the take has %2</source>
        <translation>已整理的分割点针对 %1 帧，而运动序列有 %2 帧</translation>
    </message>
    <message>
        <source>cut %1: window %2–%3 names a cut that is not in &quot;cuts&quot;</source>
        <translation>分割点 %1：窗口 %2–%3 所属的分割点不在“cuts”中</translation>
    </message>
    <message>
        <source>cut %1: window %2–%3 does not contain it</source>
        <translation>分割点 %1：窗口 %2–%3 不包含它</translation>
    </message>
    <message>
        <source>cut %1 has more than one window</source>
        <translation>分割点 %1 有不止一个窗口</translation>
    </message>
    <message>
        <source>it describes a take of %1 frames, the take has %2</source>
        <translation>它描述的是 %1 帧的运动序列，而该运动序列有 %2 帧</translation>
    </message>
</context>
<context>
    <name>EvaluationPlot</name>
    <message>
        <source>filtered Q</source>
        <translation>滤波后的 Q</translation>
    </message>
    <message>
        <source>(rad)</source>
        <translation>(rad)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间（秒）</translation>
    </message>
    <message>
        <source>dashed: true cuts, grey band: ±%1 s;  filled dot: candidate matched, hollow: extra</source>
        <translation>虚线：真值分割点，灰色带：±%1 秒；实心点：已匹配的候选分割点，空心点：多余的候选分割点</translation>
    </message>
</context>
<context>
    <name>ExportFormat</name>
    <message>
        <source>BVH (.bvh)</source>
        <translation>BVH (.bvh)</translation>
    </message>
    <message>
        <source>glTF 2.0 binary (.glb)</source>
        <translation>glTF 2.0 二进制 (.glb)</translation>
    </message>
    <message>
        <source>FBX 7.4 binary (.fbx)</source>
        <translation>FBX 7.4 二进制 (.fbx)</translation>
    </message>
</context>
<context>
    <name>ExportFormats</name>
    <message>
        <source>%1 (or %2)</source>
        <comment>a format&apos;s id and its other name</comment>
        <translation>%1（或 %2）</translation>
    </message>
</context>
<context>
    <name>FbxWriter</name>
    <message>
        <source>the file would be larger than 4 GiB, more than FBX 7.4 can address</source>
        <translation>文件将超过 4 GiB，超出 FBX 7.4 能够寻址的范围</translation>
    </message>
    <message>
        <source>frames %1 to %2 are outside the take (0 to %3)</source>
        <translation>第 %1 到 %2 帧超出了运动序列的范围（0 到 %3）</translation>
    </message>
    <message>
        <source>the take has no skeleton or no frame rate</source>
        <translation>运动序列没有骨架或没有帧率</translation>
    </message>
</context>
<context>
    <name>Features</name>
    <message>
        <source>The bone map is incomplete; the features need all nine bones.</source>
        <translation>骨骼映射不完整；特征需要全部九段骨骼。</translation>
    </message>
    <message>
        <source>The motion has %1 channels per frame but the skeleton needs %2.</source>
        <translation>运动数据每帧有 %1 个通道，但骨架需要 %2 个。</translation>
    </message>
</context>
<context>
    <name>GlSupport</name>
    <message>
        <source>no OpenGL 3.3 context could be created on the “%1” display platform</source>
        <translation>无法在“%1”显示平台上创建 OpenGL 3.3 上下文</translation>
    </message>
    <message>
        <source>the OpenGL context cannot be used on the “%1” display platform</source>
        <translation>无法在“%1”显示平台上使用 OpenGL 上下文</translation>
    </message>
    <message>
        <source>OpenGL %1.%2 is available, the 3D view needs 3.3</source>
        <translation>可用的是 OpenGL %1.%2，三维视图需要 3.3</translation>
    </message>
</context>
<context>
    <name>GltfWriter</name>
    <message>
        <source>frames %1 to %2 are outside the take (0 to %3)</source>
        <translation>第 %1 到 %2 帧超出了运动序列的范围（0 到 %3）</translation>
    </message>
</context>
<context>
    <name>LoopBrackets</name>
    <message numerus="yes">
        <source>Loop %1–%2, %n cycle(s)</source>
        <translation>
            <numerusform>循环 %1–%2，%n 个周期</numerusform>
        </translation>
    </message>
    <message>
        <source>Loop %1–%2</source>
        <translation>循环 %1–%2</translation>
    </message>
    <message numerus="yes">
        <source>Loop range of clip %1: frames %2–%3, %n whole cycle(s), %4 s. Export writes these frames, so the file plays seamlessly on repeat.</source>
        <translation>
            <numerusform>运动片段 %1 的循环范围：第 %2–%3 帧，%n 个完整周期，%4 秒。导出时写出这些帧，使文件可以无缝重复播放。</numerusform>
        </translation>
    </message>
    <message>
        <source>Loop range of clip %1: frames %2–%3, %4 s. Export writes these frames, so the file plays seamlessly on repeat.</source>
        <translation>运动片段 %1 的循环范围：第 %2–%3 帧，%4 秒。导出时写出这些帧，使文件可以无缝重复播放。</translation>
    </message>
</context>
<context>
    <name>LoopFinder</name>
    <message>
        <source>Frames %1-%2 are not a range inside the take (0-%3).</source>
        <translation>第 %1-%2 帧不是运动序列内的有效范围（0-%3）。</translation>
    </message>
    <message>
        <source>The take has no bone-angle features to find its cycles in.</source>
        <translation>该运动序列没有可用于寻找周期的骨骼夹角特征。</translation>
    </message>
    <message>
        <source>No repeating cycle found in frames %1-%2.</source>
        <translation>在第 %1-%2 帧中没有找到重复的周期。</translation>
    </message>
    <message numerus="yes">
        <source>Frames %1-%2 are too short for %n cycle(s).</source>
        <translation>
            <numerusform>第 %1-%2 帧太短，容不下 %n 个周期。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>LoopNotice</name>
    <message>
        <source>The loop of clip %1 (frames %2–%3) no longer fits inside the clip and was cleared; Undo brings it back.</source>
        <translation>运动片段 %1 的循环（第 %2–%3 帧）已不在该运动片段之内，已被清除；撤销可以恢复它。</translation>
    </message>
    <message numerus="yes">
        <source>%n loop range(s) no longer fit inside their clips and were cleared; Undo brings them back.</source>
        <translation>
            <numerusform>%n 个循环范围已不在其运动片段之内，已被清除；撤销可以恢复它们。</numerusform>
        </translation>
    </message>
    <message>
        <source>The loop of clip %1 (frames %2–%3) fits inside the clip again and is kept.</source>
        <translation>运动片段 %1 的循环（第 %2–%3 帧）重新位于该运动片段之内，予以保留。</translation>
    </message>
    <message numerus="yes">
        <source>%n loop range(s) fit inside their clips again and are kept.</source>
        <translation>
            <numerusform>%n 个循环范围重新位于其运动片段之内，予以保留。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>OpenFailureReport</name>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) could not be opened:</source>
        <translation>
            <numerusform>%n 个文件无法打开：</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) opened with problems:</source>
        <translation>
            <numerusform>%n 个文件已打开，但有问题：</numerusform>
        </translation>
    </message>
    <message>
        <source>%1; %2:</source>
        <extracomment>%1 is &quot;N files could not be opened&quot;, %2 &quot;M opened with problems&quot;</extracomment>
        <translation>%1；%2：</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) could not be opened</source>
        <translation>
            <numerusform>%n 个文件无法打开</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n opened with problems</source>
        <translation>
            <numerusform>%n 个已打开但有问题</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (opened)</source>
        <comment>a take that opened with a warning</comment>
        <translation>%1（已打开）</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (Show Details)</source>
        <translation>
            <numerusform>… 另有 %n 个（见“显示详细信息”）</numerusform>
        </translation>
    </message>
    <message>
        <source>Some Files Did Not Open</source>
        <translation>部分文件未能打开</translation>
    </message>
    <message>
        <source>Files Opened With Problems</source>
        <translation>文件已打开，但有问题</translation>
    </message>
</context>
<context>
    <name>ProjectFormat</name>
    <message>
        <source>version 1 file without a “take” object</source>
        <translation>版本 1 的文件中没有“take”对象</translation>
    </message>
</context>
<context>
    <name>ProjectLoader</name>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <source>its contents differ from when the project was saved (SHA-256)</source>
        <translation>其内容与保存项目时不同（SHA-256）</translation>
    </message>
    <message>
        <source>it has %1 frames instead of %2</source>
        <translation>它有 %1 帧，而不是 %2 帧</translation>
    </message>
    <message numerus="yes">
        <source>%n cut(s) beyond its last frame were dropped</source>
        <translation>
            <numerusform>已丢弃超出其最后一帧的 %n 个分割点</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 has changed: %2</source>
        <translation>%1 已更改：%2</translation>
    </message>
    <message>
        <source>; </source>
        <translation>；</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>%1 was not found; its cuts are kept.</source>
        <translation>找不到 %1；其分割点已保留。</translation>
    </message>
</context>
<context>
    <name>ProjectLock</name>
    <message>
        <source>process %1 (%2) on %3</source>
        <translation>进程 %1（%2，主机 %3）</translation>
    </message>
</context>
<context>
    <name>ProjectPrefetch</name>
    <message>
        <source>the project file was already read ahead and handed over</source>
        <translation>项目文件已经预先读取并交出</translation>
    </message>
</context>
<context>
    <name>ProjectReader</name>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>对象</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>数组</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>字符串</translation>
    </message>
    <message>
        <source>true or false</source>
        <translation>true 或 false</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>数字</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>空</translation>
    </message>
    <message>
        <source>expected %1, found %2</source>
        <translation>应为%1，实际为%2</translation>
    </message>
    <message>
        <source>negative frame count %1</source>
        <translation>帧数为负数：%1</translation>
    </message>
    <message>
        <source>no source path</source>
        <translation>没有源文件路径</translation>
    </message>
    <message>
        <source>expected [&quot;fromJoint&quot;, &quot;toJoint&quot;]</source>
        <translation>应为 [&quot;fromJoint&quot;, &quot;toJoint&quot;]</translation>
    </message>
    <message>
        <source>an object or null</source>
        <translation>对象或 null</translation>
    </message>
    <message>
        <source>%1 is not between 0 and 1</source>
        <translation>%1 不在 0 到 1 之间</translation>
    </message>
    <message>
        <source>%1 Hz is not above 0</source>
        <translation>%1 Hz 不大于 0</translation>
    </message>
    <message>
        <source>expected &quot;confirmed&quot; or &quot;candidate&quot;, found &quot;%1&quot;</source>
        <translation>应为“confirmed”或“candidate”，实际为“%1”</translation>
    </message>
    <message>
        <source>frame %1 is outside the take (cuts go from frame 1 to %2)</source>
        <translation>第 %1 帧超出了运动序列范围（分割点可在第 1 帧到第 %2 帧之间）</translation>
    </message>
    <message>
        <source>frame %1 is not after the previous cut at frame %2 (cuts must be sorted and unique)</source>
        <translation>第 %1 帧不在上一个分割点（第 %2 帧）之后（分割点必须有序且不重复）</translation>
    </message>
    <message numerus="yes">
        <source>%1 entries for %n clip(s)</source>
        <translation>
            <numerusform>%1 个条目，但有 %n 个运动片段</numerusform>
        </translation>
    </message>
    <message>
        <source>The project file does not exist.</source>
        <translation>项目文件不存在。</translation>
    </message>
    <message>
        <source>Cannot open the project file: %1</source>
        <translation>无法打开项目文件：%1</translation>
    </message>
    <message>
        <source>The project file is too large (%1 MB).</source>
        <translation>项目文件太大（%1 MB）。</translation>
    </message>
    <message>
        <source>not valid JSON: %1</source>
        <translation>不是有效的 JSON：%1</translation>
    </message>
    <message>
        <source>not a MocapCut project (the file is not a JSON object)</source>
        <translation>不是 MocapCut 项目（文件不是 JSON 对象）</translation>
    </message>
    <message>
        <source>not a MocapCut project (&quot;format&quot; is not &quot;%1&quot;)</source>
        <translation>不是 MocapCut 项目（“format”不是“%1”）</translation>
    </message>
    <message>
        <source>This project was saved by a newer MocapCut (%1, format version %2); this version reads up to format version %3. Open it with a newer MocapCut; it has not been changed.</source>
        <translation>该项目由更新版本的 MocapCut（%1，格式版本 %2）保存；当前版本最高只能读取格式版本 %3。请使用更新版本的 MocapCut 打开；该文件未被修改。</translation>
    </message>
    <message>
        <source>unknown format version %1</source>
        <translation>未知的格式版本 %1</translation>
    </message>
    <message>
        <source>cannot upgrade from format version %1: %2</source>
        <translation>无法从格式版本 %1 升级：%2</translation>
    </message>
    <message>
        <source>negative animation index %1</source>
        <translation>动画编号 %1 为负数</translation>
    </message>
    <message>
        <source>frames %1–%2 are not a range inside the take (frames 0 to %3)</source>
        <translation>第 %1–%2 帧不是运动序列内的范围（第 0 帧到第 %3 帧）</translation>
    </message>
    <message>
        <source>frame %1 is not after the previous suggestion, which ends at frame %2</source>
        <translation>第 %1 帧不在上一个建议之后（上一个建议结束于第 %2 帧）</translation>
    </message>
    <message>
        <source>a suggestion needs a label</source>
        <translation>建议必须带有标签</translation>
    </message>
    <message>
        <source>frames %1-%2 are not a loop inside the take (frames 0-%3)</source>
        <translation>第 %1-%2 帧不是运动序列内的循环（第 0-%3 帧）</translation>
    </message>
    <message>
        <source>%1 is not a number of cycles</source>
        <translation>%1 不是有效的周期数</translation>
    </message>
    <message>
        <source>%1: the loop %2–%3 of clip %4 lies outside the clip (frames %5–%6) and was dropped.</source>
        <translation>%1：片段 %4 的循环范围 %2–%3 超出了该片段（第 %5–%6 帧），已被丢弃。</translation>
    </message>
    <message>
        <source>a proposal needs the detector that made it</source>
        <translation>提议需要注明提出它的检测器</translation>
    </message>
    <message>
        <source>%1 s is not a frame time</source>
        <translation>%1 秒不是有效的帧时长</translation>
    </message>
    <message>
        <source>“%1” is not a date and time (ISO 8601, such as 2026-12-24T01:02:03Z)</source>
        <translation>“%1”不是日期和时间（ISO 8601，例如 2026-12-24T01:02:03Z）</translation>
    </message>
    <message>
        <source>proposed cut %1</source>
        <translation>提议的第 %1 个分割点</translation>
    </message>
    <message>
        <source>cut %1</source>
        <translation>第 %1 个分割点</translation>
    </message>
    <message>
        <source>clip %1</source>
        <translation>第 %1 个运动片段</translation>
    </message>
    <message>
        <source>rejected cut %1</source>
        <translation>第 %1 个被拒绝的分割点</translation>
    </message>
    <message>
        <source>label suggestion %1</source>
        <translation>第 %1 个建议标签</translation>
    </message>
    <message>
        <source>proposed label %1</source>
        <translation>提议的第 %1 个标签</translation>
    </message>
    <message>
        <source>dismissed suggestion %1</source>
        <translation>第 %1 个已忽略的建议</translation>
    </message>
    <message>
        <source>take %1</source>
        <translation>第 %1 个运动序列</translation>
    </message>
    <message>
        <source>%1: %2 (%3)</source>
        <translation>%1：%2（%3）</translation>
    </message>
    <message>
        <source>%1: %2: %3 (%4)</source>
        <extracomment>%1 the take (its file), %2 the place in the take (&quot;cut 2 frame&quot;), %3 what is wrong, %4 the place in the file</extracomment>
        <translation>%1：%2：%3（%4）</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <comment>a take&apos;s name and its source file</comment>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>a whole number</source>
        <translation>整数</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>文件为空</translation>
    </message>
    <message>
        <source>the file contains only whitespace</source>
        <translation>文件只包含空白字符</translation>
    </message>
    <message>
        <source>%1</source>
        <comment>a field of the project file by its key, as in &quot;cut 2 frame&quot;</comment>
        <translation>%1 字段</translation>
    </message>
</context>
<context>
    <name>ProjectWriter</name>
    <message>
        <source>Cannot save %1: %2</source>
        <translation>无法保存 %1：%2</translation>
    </message>
    <message>
        <source>the file was written by a newer MocapCut (format version %1); it is left untouched.</source>
        <translation>该文件由更新版本的 MocapCut（格式版本 %1）写入；未作任何改动。</translation>
    </message>
    <message>
        <source>the disk is full: the project needs %1 and only %2 are free on %3. Free some space or save the project on another disk.</source>
        <translation>磁盘已满：项目需要 %1，而 %3 上只剩 %2 可用。请释放空间，或将项目保存到其他磁盘。</translation>
    </message>
    <message>
        <source>the folder %1 is on a read-only disk; save the project somewhere else.</source>
        <translation>文件夹 %1 位于只读磁盘上；请将项目保存到其他位置。</translation>
    </message>
    <message>
        <source>the folder %1 does not exist.</source>
        <translation>文件夹 %1 不存在。</translation>
    </message>
    <message>
        <source>%1 is a folder, not a file.</source>
        <translation>%1 是文件夹，不是文件。</translation>
    </message>
    <message>
        <source>permission denied: you may not write in the folder %1; save the project somewhere else.</source>
        <translation>权限不足：不能写入文件夹 %1；请将项目保存到其他位置。</translation>
    </message>
    <message>
        <source>the file could not be written (%1).</source>
        <translation>无法写入文件（%1）。</translation>
    </message>
    <message>
        <source>Cannot save %1: another program changed the file after it was opened here. Saving would overwrite those changes; use Save As to keep both.</source>
        <translation>无法保存 %1：此文件在这里打开之后已被其他程序修改。保存会覆盖那些修改；请使用“另存为”以保留两者。</translation>
    </message>
</context>
<context>
    <name>QProgressDialog</name>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
</context>
<context>
    <name>RegularFile</name>
    <message>
        <source>%1 does not exist</source>
        <translation>%1 不存在</translation>
    </message>
    <message>
        <source>%1 is a folder, not a file</source>
        <translation>%1 是文件夹，不是文件</translation>
    </message>
    <message>
        <source>%1 is not a regular file (a device, a pipe or a socket)</source>
        <translation>%1 不是普通文件（是设备、管道或套接字）</translation>
    </message>
</context>
<context>
    <name>ReviewSession</name>
    <message>
        <source>The review is finished.</source>
        <translation>审阅已结束。</translation>
    </message>
    <message>
        <source>Only a cut can be nudged; this is a label.</source>
        <translation>只能微调分割点；这是一个标签。</translation>
    </message>
    <message>
        <source>This cut is no longer there.</source>
        <translation>这个分割点已经不存在。</translation>
    </message>
</context>
<context>
    <name>Similarity</name>
    <message>
        <source>There is no take %1.</source>
        <translation>没有运动序列 %1。</translation>
    </message>
    <message>
        <source>Take %1 has no bone-angle features.</source>
        <translation>运动序列 %1 没有骨骼夹角特征。</translation>
    </message>
    <message>
        <source>Frames %1-%2 are not inside the take (0-%3).</source>
        <translation>第 %1-%2 帧不在运动序列范围内（0-%3）。</translation>
    </message>
    <message>
        <source>The range is too short to search for: select at least %1 frames.</source>
        <translation>范围太短，无法检索：请至少选择 %1 帧。</translation>
    </message>
</context>
<context>
    <name>TakeFilter</name>
    <message>
        <source>curated</source>
        <translation>已整理</translation>
    </message>
    <message>
        <source>uncurated</source>
        <translation>未整理</translation>
    </message>
    <message>
        <source>proposed</source>
        <translation>已提议</translation>
    </message>
    <message>
        <source>missing</source>
        <translation>缺失</translation>
    </message>
    <message>
        <source>changed</source>
        <translation>已更改</translation>
    </message>
    <message>
        <source>modified</source>
        <translation>已修改</translation>
    </message>
</context>
<context>
    <name>TakeFormat</name>
    <message>
        <source>BVH files</source>
        <translation>BVH 文件</translation>
    </message>
    <message>
        <source>CMU ASF/AMC</source>
        <translation>CMU ASF/AMC</translation>
    </message>
    <message>
        <source>FBX files</source>
        <translation>FBX 文件</translation>
    </message>
    <message>
        <source>glTF 2.0 files</source>
        <translation>glTF 2.0 文件</translation>
    </message>
    <message>
        <source>Collada files</source>
        <translation>Collada 文件</translation>
    </message>
    <message>
        <source>Motion capture takes (%1)</source>
        <translation>动作捕捉数据 (%1)</translation>
    </message>
</context>
<context>
    <name>TakeLoader</name>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
</context>
<context>
    <name>TakeReader</name>
    <message>
        <source>an .asf file holds only a skeleton; open one of its .amc motion files instead</source>
        <translation>.asf 文件只包含骨架；请改为打开与之对应的某个 .amc 运动文件</translation>
    </message>
    <message>
        <source>unknown file type &apos;%1&apos;; MocapCut reads %2 files</source>
        <translation>未知的文件类型“%1”；MocapCut 可以读取 %2 文件</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Interactive segmentation of motion-capture takes into clips.</source>
        <translation>将动作捕捉运动序列交互式地分割为运动片段。</translation>
    </message>
    <message>
        <source>User interface language (e.g. en, zh_CN).</source>
        <translation>界面语言（例如 en、zh_CN）。</translation>
    </message>
    <message>
        <source>language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>Ground-truth JSON of the take opened first (true cuts and scores).</source>
        <translation>首个打开的运动序列的真值标注 JSON（真值分割点和评分）。</translation>
    </message>
    <message>
        <source>file</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Takes (%1) or a project (.mocapcut) to open.</source>
        <translation>要打开的运动序列（%1）或项目（.mocapcut）。</translation>
    </message>
</context>
<context>
    <name>mocapcut::AnalysisProgress</name>
    <message>
        <source>Analysing takes for the feature cache: %1 of %2</source>
        <translation>正在为特征缓存分析运动序列：第 %1 个，共 %2 个</translation>
    </message>
</context>
<context>
    <name>mocapcut::AutosaveManager</name>
    <message>
        <source>Cannot create the recovery folder %1.</source>
        <translation>无法创建恢复文件夹 %1。</translation>
    </message>
    <message>
        <source>Cannot write the recovery file %1: %2</source>
        <translation>无法写入恢复文件 %1：%2</translation>
    </message>
</context>
<context>
    <name>mocapcut::BoneMappingDialog</name>
    <message>
        <source>For each bone choose the joint nearer the root and the joint farther from it. The feature is the angle of each limb bone to the spine axis.</source>
        <translation>为每根骨骼选择靠近根部的关节和远离根部的关节。特征是每根肢体骨骼与脊柱轴之间的夹角。</translation>
    </message>
    <message>
        <source>Bone</source>
        <translation>骨骼</translation>
    </message>
    <message>
        <source>From joint</source>
        <translation>起始关节</translation>
    </message>
    <message>
        <source>To joint</source>
        <translation>终止关节</translation>
    </message>
    <message>
        <source>Preset…</source>
        <translation>预设…</translation>
    </message>
    <message>
        <source>&amp;Automatic</source>
        <translation>自动(&amp;A)</translation>
    </message>
    <message>
        <source>The map MocapCut finds from the joint names</source>
        <translation>MocapCut 根据关节名称找到的映射</translation>
    </message>
    <message>
        <source>Every bone is mapped.</source>
        <translation>所有骨骼均已映射。</translation>
    </message>
    <message>
        <source>Bone Mapping – %1</source>
        <extracomment>%1 is the take&apos;s file name</extracomment>
        <translation>骨骼映射 – %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; (%2)</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;（%2）</translation>
    </message>
</context>
<context>
    <name>mocapcut::ChartOverview</name>
    <message>
        <source>The whole take: the box is the part the chart shows. Drag the box to pan, click to jump there.</source>
        <translation>整个运动序列：方框是图表当前显示的部分。拖动方框可平移，点击可跳转到该处。</translation>
    </message>
</context>
<context>
    <name>mocapcut::ClipTableModel</name>
    <message numerus="yes">
        <source>Clip %1: frames %2–%3 (%n frames, %4 s)</source>
        <translation>
            <numerusform>运动片段 %1：第 %2–%3 帧（%n 帧，%4 秒）</numerusform>
        </translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>标签</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>起始帧</translation>
    </message>
    <message>
        <source>End</source>
        <translation>结束帧</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>时长（秒）</translation>
    </message>
    <message>
        <source>Exclude</source>
        <translation>排除</translation>
    </message>
    <message>
        <source>First frame of the clip</source>
        <translation>运动片段的第一帧</translation>
    </message>
    <message>
        <source>Last frame of the clip (inclusive)</source>
        <translation>运动片段的最后一帧（包含该帧）</translation>
    </message>
    <message>
        <source>Leave this clip out of the export</source>
        <translation>导出时不包含此运动片段</translation>
    </message>
    <message>
        <source>Suggested from the project&apos;s curated takes: “%1”, confidence %2 %. Accept it, or type another label.</source>
        <translation>根据本项目已整理的运动序列建议：“%1”，置信度 %2%。可以接受它，或输入其他标签。</translation>
    </message>
    <message>
        <source>%1–%2</source>
        <comment>a clip&apos;s loop range: first and last frame</comment>
        <translation>%1–%2</translation>
    </message>
    <message>
        <source>No loop range: export writes the whole clip. Clip ▸ Make Loop… finds one.</source>
        <translation>没有循环范围：导出时写出整个运动片段。运动片段 ▸ 制作循环… 可以找出一个。</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>循环</translation>
    </message>
    <message>
        <source>The frames export writes as a seamless loop (Clip ▸ Make Loop…)</source>
        <translation>导出时作为无缝循环写出的帧（运动片段 ▸ 制作循环…）</translation>
    </message>
    <message>
        <source>%1–%2 ×%3</source>
        <comment>a clip&apos;s loop range: first and last frame, times its whole cycles</comment>
        <translation>%1–%2 ×%3</translation>
    </message>
    <message>
        <source>%1? %2 %</source>
        <comment>a label the project&apos;s curated takes suggest (shown in grey italics), and its confidence</comment>
        <translation>%1? %2%</translation>
    </message>
</context>
<context>
    <name>mocapcut::ClipsPanel</name>
    <message>
        <source>Accept</source>
        <comment>a suggested label</comment>
        <translation>接受</translation>
    </message>
    <message>
        <source>Give the selected clip its suggested label (a label you typed is never replaced)</source>
        <translation>把所选运动片段的建议标签设为它的标签（你输入的标签永远不会被替换）</translation>
    </message>
    <message>
        <source>Give every clip without a label its suggested label, as one undo step</source>
        <translation>为每个没有标签的运动片段设上建议标签，作为一次撤销步骤</translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s) with a suggested label, learned from this project</source>
        <translation>
            <numerusform>%n 个运动片段有从本项目学习到的建议标签</numerusform>
        </translation>
    </message>
    <message>
        <source>Accept All Labels</source>
        <comment>suggested labels</comment>
        <translation>全部接受建议标签</translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s) with a suggested label, learned only from other performers&apos; takes: check them</source>
        <translation>
            <numerusform>%n 个运动片段有建议标签，仅从其他表演者的运动序列学到：请检查</numerusform>
        </translation>
    </message>
    <message>
        <source>No curated take of this project is of this take&apos;s performer (by the bone lengths); across performers the library often takes one exercise for another.</source>
        <translation>本项目已整理的运动序列中没有此运动序列的表演者（按骨骼长度判断）；跨表演者时，动画库常把一种练习当成另一种。</translation>
    </message>
</context>
<context>
    <name>mocapcut::DetectionPanel</name>
    <message>
        <source>&amp;Method</source>
        <translation>方法(&amp;M)</translation>
    </message>
    <message>
        <source>&amp;Low-pass</source>
        <translation>低通滤波(&amp;L)</translation>
    </message>
    <message>
        <source>Cutoff frequency of the zero-phase low-pass filter applied to Q</source>
        <translation>对 Q 进行零相位低通滤波的截止频率</translation>
    </message>
    <message>
        <source>&amp;Re-detect</source>
        <translation>重新检测(&amp;R)</translation>
    </message>
    <message>
        <source>Run the detector again; confirmed cuts are kept</source>
        <translation>重新运行检测；已确认的分割点会保留</translation>
    </message>
    <message>
        <source>Confirm every candidate cut</source>
        <translation>确认所有候选分割点</translation>
    </message>
    <message>
        <source>No take open.</source>
        <translation>没有打开的运动序列。</translation>
    </message>
    <message>
        <source>%1 · %2 · %3</source>
        <comment>candidates, confirmed, clips</comment>
        <translation>%1 · %2 · %3</translation>
    </message>
    <message numerus="yes">
        <source>%n candidate(s)</source>
        <translation>
            <numerusform>%n 个候选分割点</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n confirmed</source>
        <translation>
            <numerusform>%n 个已确认</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s)</source>
        <translation>
            <numerusform>%n 个运动片段</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <comment>the summary, then the number of suggested labels</comment>
        <translation>%1 · %2</translation>
    </message>
    <message numerus="yes">
        <source>%n suggested label(s)</source>
        <translation>
            <numerusform>%n 个建议标签</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Accept All Cuts</source>
        <translation>全部确认分割点(&amp;A)</translation>
    </message>
</context>
<context>
    <name>mocapcut::DocumentController</name>
    <message>
        <source>MocapCut projects (*.%1)</source>
        <translation>MocapCut 项目 (*.%1)</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Do you want to save them?</source>
        <translation>项目有未保存的更改。是否保存？</translation>
    </message>
    <message>
        <source>Open Takes</source>
        <translation>打开运动序列</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>正在读取 %1…</translation>
    </message>
    <message>
        <source>Loading %1 was cancelled</source>
        <translation>已取消加载 %1</translation>
    </message>
    <message>
        <source>Cannot Open Take</source>
        <translation>无法打开运动序列</translation>
    </message>
    <message>
        <source>Bone Map Incomplete</source>
        <translation>骨骼映射不完整</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>正在打开 %1…</translation>
    </message>
    <message>
        <source>Opening the project was cancelled</source>
        <translation>已取消打开项目</translation>
    </message>
    <message>
        <source>Cannot Open Project</source>
        <translation>无法打开项目</translation>
    </message>
    <message>
        <source>Project Opened With Warnings</source>
        <translation>项目已打开，但有警告</translation>
    </message>
    <message>
        <source>Cannot Open File</source>
        <translation>无法打开文件</translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation>项目另存为</translation>
    </message>
    <message>
        <source>Cannot Save Project</source>
        <translation>无法保存项目</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>Recover Unsaved Work</source>
        <translation>恢复未保存的工作</translation>
    </message>
    <message numerus="yes">
        <source>MocapCut found unsaved work from %1 (%n take(s), autosaved %2). Recover it?</source>
        <translation>
            <numerusform>MocapCut 发现了 %1 中未保存的工作（%n 个运动序列，自动保存于 %2）。是否恢复？</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot Recover</source>
        <translation>无法恢复</translation>
    </message>
    <message>
        <source>Export Clips To</source>
        <translation>将运动片段导出到</translation>
    </message>
    <message>
        <source>Select a clip to export first</source>
        <translation>请先选择要导出的运动片段</translation>
    </message>
    <message>
        <source>Cannot Export</source>
        <translation>无法导出</translation>
    </message>
    <message>
        <source>The take&apos;s motion is not loaded (source missing).</source>
        <translation>该运动序列的运动数据未加载（源文件缺失）。</translation>
    </message>
    <message>
        <source>Exporting clips…</source>
        <translation>正在导出运动片段…</translation>
    </message>
    <message>
        <source>Export Failed</source>
        <translation>导出失败</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n clip(s) to %1</source>
        <translation>
            <numerusform>已将 %n 个运动片段导出到 %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Exported clip %1 to %2</source>
        <translation>已将运动片段 %1 导出到 %2</translation>
    </message>
    <message>
        <source>Project Already Open</source>
        <translation>项目已被打开</translation>
    </message>
    <message>
        <source>%1 is open in another MocapCut window.</source>
        <translation>%1 已在另一个 MocapCut 窗口中打开。</translation>
    </message>
    <message>
        <source>%1 is open in another MocapCut window (%2).</source>
        <translation>%1 已在另一个 MocapCut 窗口中打开（%2）。</translation>
    </message>
    <message>
        <source>Open &amp;Read-Only</source>
        <translation>以只读方式打开(&amp;R)</translation>
    </message>
    <message>
        <source>Open &amp;Anyway</source>
        <translation>仍然打开(&amp;A)</translation>
    </message>
    <message>
        <source>%1 is open in another window: opened read-only</source>
        <translation>%1 已在另一个窗口中打开：已以只读方式打开</translation>
    </message>
    <message>
        <source>Choose a file name with Save As.</source>
        <translation>请用“另存为”选择文件名。</translation>
    </message>
    <message>
        <source>%1 is open read-only because another MocapCut window has it open; save it under another name.</source>
        <translation>%1 以只读方式打开，因为另一个 MocapCut 窗口正在使用它；请用其他名称保存。</translation>
    </message>
    <message>
        <source>%1 is open in another MocapCut window; close it there or choose another name.</source>
        <translation>%1 已在另一个 MocapCut 窗口中打开；请先在那里关闭，或选择其他名称。</translation>
    </message>
    <message>
        <source>&amp;Recover</source>
        <translation>恢复(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Delete Recovered Work</source>
        <translation>删除恢复的内容(&amp;D)</translation>
    </message>
    <message>
        <source>Decide &amp;Later</source>
        <translation>以后再决定(&amp;L)</translation>
    </message>
    <message>
        <source>Recover opens the work as it was when it was autosaved; save it to keep it.
Delete Recovered Work throws the autosaved copy away; your project file stays as you last saved it.
Decide Later keeps the autosaved copy and asks again the next time MocapCut starts.</source>
        <translation>“恢复”打开自动保存时的工作内容；请保存以保留它。
“删除恢复的内容”丢弃自动保存的副本；你的项目文件保持上次保存时的样子。
“以后再决定”保留自动保存的副本，下次启动 MocapCut 时再询问。</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>%1 copy</source>
        <comment>file name proposed when saving a read-only project elsewhere</comment>
        <translation>%1 副本</translation>
    </message>
    <message>
        <source>Locate %1</source>
        <translation>定位 %1</translation>
    </message>
    <message>
        <source>Locate Source File</source>
        <translation>定位源文件</translation>
    </message>
    <message>
        <source>%1 now uses %2.</source>
        <translation>%1 现在使用 %2。</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>……以及另外 %n 个</numerusform>
        </translation>
    </message>
    <message>
        <source>Replace Files?</source>
        <translation>替换文件？</translation>
    </message>
    <message numerus="yes">
        <source>The folder %1 already holds %n file(s) this export would write. Replace them?</source>
        <translation>
            <numerusform>文件夹 %1 中已有 %n 个本次导出要写入的文件。要替换它们吗？</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Replace</source>
        <translation>替换(&amp;R)</translation>
    </message>
    <message>
        <source>Nothing exported: the folder already holds those files</source>
        <translation>未导出：文件夹中已有这些文件</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message numerus="yes">
        <source>%1 holds %n animation(s); each is a take of its own</source>
        <translation>
            <numerusform>%1 包含 %n 个动画；每个动画是一个单独的运动序列</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1: %n frame(s)</source>
        <translation>
            <numerusform>%1：%n 帧</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Feature cache: %n take(s) analysed</source>
        <translation>
            <numerusform>特征缓存：已分析 %n 个运动序列</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Export cancelled: %n clip(s) written to %1 before it stopped</source>
        <translation>
            <numerusform>导出已取消：停止前已将 %n 个运动片段写入 %1</numerusform>
        </translation>
    </message>
    <message>
        <source>manifest.json is merged, not replaced: clips it lists from other exports stay listed.</source>
        <translation>manifest.json 会被合并而不是替换：其中列出的其他导出的运动片段仍会保留。</translation>
    </message>
    <message>
        <source>Exported %1 of %2 to %3</source>
        <extracomment>%1 is &quot;N clips&quot;, %2 &quot;M takes&quot;, %3 the folder</extracomment>
        <translation>已将 %2中的 %1导出到 %3</translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s)</source>
        <translation>
            <numerusform>%n 个运动片段</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n take(s)</source>
        <translation>
            <numerusform>%n 个运动序列</numerusform>
        </translation>
    </message>
    <message>
        <source>Read-only lets you look and edit, but saving asks for a new file.
Open Anyway lets both windows save to the same file; the other window keeps the lock, and a window whose file the other saved meanwhile is told so and saves under a new name.</source>
        <translation>只读：可以查看和编辑，但保存时会要求另选文件。
仍然打开：两个窗口都可以保存到同一个文件；锁仍由另一个窗口持有，若文件已被另一个窗口保存过，本窗口保存时会收到提示并需另存为新文件。</translation>
    </message>
    <message numerus="yes">
        <source>Take ▸ Locate Source File… points a take to the file it should use now (%n take(s) without a source file).</source>
        <translation>
            <numerusform>用“运动序列 ▸ 定位源文件…”把运动序列指向它现在应使用的文件（%n 个运动序列没有源文件）。</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: not a take (%2) or a MocapCut project</source>
        <translation>%1：不是运动序列（%2），也不是 MocapCut 项目</translation>
    </message>
    <message>
        <source>Cannot Open Folder</source>
        <translation>无法打开文件夹</translation>
    </message>
    <message>
        <source>%1: no take in this folder or below it (%2)</source>
        <translation>%1：此文件夹及其子文件夹中没有运动序列（%2）</translation>
    </message>
    <message numerus="yes">
        <source>MocapCut found unsaved work of an untitled project (%n take(s), autosaved %1). Recover it?</source>
        <translation>
            <numerusform>MocapCut 发现了未命名项目中未保存的工作（%n 个运动序列，自动保存于 %1）。是否恢复？</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <comment>takes not exported</comment>
        <translation>
            <numerusform>……另有 %n 个</numerusform>
        </translation>
    </message>
    <message>
        <source>Some Takes Were Not Exported</source>
        <translation>部分运动序列未导出</translation>
    </message>
    <message numerus="yes">
        <source>The source files of %n take(s) are missing, so their clips were not exported; the other takes&apos; clips were:
%1</source>
        <translation>
            <numerusform>%n 个运动序列的源文件缺失，因此未导出其运动片段；其他运动序列的运动片段已导出：
%1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exports %n clip(s) of %1 (clips marked Exclude are left out).</source>
        <translation>
            <numerusform>导出 %1 的 %n 个运动片段（标为“排除”的片段不导出）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exports the clips of every take of the project (%n take(s)).</source>
        <translation>
            <numerusform>导出项目中每个运动序列的运动片段（共 %n 个运动序列）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 %n of them not curated yet: their clips are cut where their cuts stand now, candidates included.</source>
        <translation>
            <numerusform>%1其中 %n 个尚未整理：按其当前的分割点（包括候选分割点）切分运动片段。</numerusform>
        </translation>
    </message>
    <message>
        <source>Exports clip %1 of %2 (frames %3–%4).</source>
        <translation>导出 %2 的运动片段 %1（第 %3–%4 帧）。</translation>
    </message>
</context>
<context>
    <name>mocapcut::ExportFolderDialog</name>
    <message>
        <source>&amp;Export Here</source>
        <translation>导出到此处(&amp;E)</translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation>文件夹：</translation>
    </message>
    <message>
        <source>Cannot create the folder %1.</source>
        <translation>无法创建文件夹 %1。</translation>
    </message>
</context>
<context>
    <name>mocapcut::ExportFormatDialog</name>
    <message>
        <source>Export Format</source>
        <translation>导出格式</translation>
    </message>
    <message>
        <source>&amp;Format</source>
        <translation>格式(&amp;F)</translation>
    </message>
    <message>
        <source>One file per clip</source>
        <translation>每个运动片段一个文件</translation>
    </message>
    <message>
        <source>One file per take, each clip a named animation</source>
        <translation>每个运动序列一个文件，每个运动片段为一个命名动画</translation>
    </message>
    <message>
        <source>F&amp;iles</source>
        <translation>文件(&amp;I)</translation>
    </message>
    <message numerus="yes">
        <source> frame(s)</source>
        <comment>after the seam blend&apos;s frame count</comment>
        <translation>
            <numerusform> 帧</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Blend loop seams over</source>
        <translation>混合循环接缝(&amp;B)，持续</translation>
    </message>
    <message>
        <source>Clips with a loop range (Clip ▸ Make Loop…): their last frames are eased into the frames before the first, so the file plays seamlessly on repeat. The manifest names the blend.</source>
        <translation>有循环范围的运动片段（运动片段 ▸ 制作循环…）：把最后几帧平滑过渡到第一帧之前的帧，使文件可以无缝重复播放。清单中会注明混合帧数。</translation>
    </message>
    <message numerus="yes">
        <source>&amp;Only the %n curated take(s)</source>
        <translation>
            <numerusform>仅导出 %n 个已整理的运动序列(&amp;O)</numerusform>
        </translation>
    </message>
    <message>
        <source>Leave out the takes not curated yet: their cuts and labels are still proposals</source>
        <translation>不导出尚未整理的运动序列：它们的分割点和标签仍是提议</translation>
    </message>
</context>
<context>
    <name>mocapcut::GroundTruthController</name>
    <message>
        <source>Open a take before importing its ground truth.</source>
        <translation>请先打开运动序列，再导入其真值标注。</translation>
    </message>
    <message>
        <source>Import Ground Truth for %1</source>
        <translation>为 %1 导入真值标注</translation>
    </message>
    <message>
        <source>Ground truth (*.json);;All files (*)</source>
        <translation>真值标注 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>%1: not a ground-truth file.</source>
        <translation>%1：不是真值标注文件。</translation>
    </message>
    <message>
        <source>%1: annotated for %2 frames, but take %3 has %4 frames.</source>
        <translation>%1：标注的是 %2 帧，但运动序列 %3 有 %4 帧。</translation>
    </message>
    <message>
        <source>%1: cut at frame %2 lies outside take %3 (frames 0 to %4).</source>
        <translation>%1：第 %2 帧的分割点超出了运动序列 %3 的范围（第 0 帧到第 %4 帧）。</translation>
    </message>
    <message>
        <source>Ground truth of &quot;%1&quot; imported for take &quot;%2&quot;.</source>
        <translation>已为运动序列“%2”导入“%1”的真值标注。</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n true cut(s) for %1.</source>
        <translation>
            <numerusform>已为 %1 导入 %n 个真值分割点。</numerusform>
        </translation>
    </message>
    <message>
        <source>Import Ground Truth</source>
        <translation>导入真值标注</translation>
    </message>
</context>
<context>
    <name>mocapcut::GroundTruthPanel</name>
    <message>
        <source>No take.</source>
        <translation>没有运动序列。</translation>
    </message>
    <message>
        <source>No ground truth for this take. Use File ▸ Import Ground Truth…</source>
        <translation>该运动序列没有真值标注。请使用“文件 ▸ 导入真值标注…”</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n true cut(s)</source>
        <translation>
            <numerusform>%1：%n 个真值分割点</numerusform>
        </translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 / %2 / %3</source>
        <translation>%1 / %2 / %3</translation>
    </message>
    <message>
        <source>Edits to reach the truth (±%1 s):</source>
        <translation>达到真值所需的编辑（±%1 秒）：</translation>
    </message>
    <message>
        <source>from the current cuts: %1</source>
        <translation>从当前分割点开始：%1</translation>
    </message>
    <message>
        <source>from the detector&apos;s candidates: %1</source>
        <translation>从检测到的候选分割点开始：%1</translation>
    </message>
    <message>
        <source>from an empty timeline: %1</source>
        <translation>从空白时间线开始：%1</translation>
    </message>
    <message>
        <source>Precision</source>
        <translation>查准率</translation>
    </message>
    <message>
        <source>Recall</source>
        <translation>查全率</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>±%1 s</source>
        <translation>±%1 秒</translation>
    </message>
    <message>
        <source>%1 (delete %2, insert %3, drag %4)</source>
        <translation>%1（删除 %2 次，插入 %3 次，拖动 %4 次）</translation>
    </message>
    <message>
        <source>Mean
offset</source>
        <translation>平均偏移</translation>
    </message>
    <message>
        <source>Matched /
cuts / true</source>
        <translation>匹配 / 分割点 / 真值</translation>
    </message>
</context>
<context>
    <name>mocapcut::LabelDelegate</name>
    <message>
        <source>label, e.g. walk</source>
        <translation>标签，例如 walk</translation>
    </message>
</context>
<context>
    <name>mocapcut::LanguageMenu</name>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>Switch the user interface to %1</source>
        <translation>将界面语言切换为%1</translation>
    </message>
</context>
<context>
    <name>mocapcut::LibraryClipsDialog</name>
    <message numerus="yes">
        <source>&amp;Export %n Selected…</source>
        <translation>
            <numerusform>导出所选的 %n 个(&amp;E)…</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Export Selected…</source>
        <translation>导出所选(&amp;E)…</translation>
    </message>
    <message>
        <source>Clips by Label</source>
        <translation>按标签查找片段</translation>
    </message>
    <message>
        <source>&amp;Label:</source>
        <translation>标签(&amp;L)：</translation>
    </message>
    <message>
        <source>every labelled clip</source>
        <translation>所有已标注的片段</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>播放(&amp;P)</translation>
    </message>
    <message>
        <source>Show the clip in its take and play it (its loop, when it has one)</source>
        <translation>在其运动序列中显示该片段并播放（有循环时播放循环）</translation>
    </message>
    <message>
        <source>Write the selected clips through the project&apos;s export: one folder, one manifest</source>
        <translation>通过项目的导出写出所选片段：一个文件夹，一个清单</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message numerus="yes">
        <source>%n labelled clip(s)</source>
        <translation>
            <numerusform>%n 个已标注的片段</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s) labelled “%1”</source>
        <translation>
            <numerusform>%n 个标签为“%1”的片段</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 in %2</source>
        <extracomment>&quot;3 clips labelled “JumpJack”&quot; in &quot;2 takes&quot;</extracomment>
        <translation>%1，分布在 %2中</translation>
    </message>
    <message numerus="yes">
        <source>%n take(s)</source>
        <translation>
            <numerusform>%n 个运动序列</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::LibraryClipsModel</name>
    <message>
        <source>Excluded from export in its take; Export Selected writes it all the same</source>
        <translation>在其运动序列中标为导出时排除；“导出所选”仍会写出它</translation>
    </message>
    <message>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message numerus="yes">
        <source>%1–%2, %n cycle(s)</source>
        <translation>
            <numerusform>%1–%2，%n 个周期</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (excluded)</source>
        <translation>%1（排除）</translation>
    </message>
    <message>
        <source>Take</source>
        <translation>运动序列</translation>
    </message>
    <message>
        <source>Clip</source>
        <translation>片段</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>帧范围</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>循环</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>标签</translation>
    </message>
</context>
<context>
    <name>mocapcut::LibraryProgress</name>
    <message>
        <source>Learning from this project…</source>
        <translation>正在从本项目学习…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stop learning proposals; the takes keep the ones they have</source>
        <translation>停止学习建议；各运动序列保留已有的建议</translation>
    </message>
</context>
<context>
    <name>mocapcut::LibraryProposer</name>
    <message>
        <source>The project has no curated take any more; the other takes keep their proposals.</source>
        <translation>项目中已没有整理过的运动序列；其他运动序列保留它们的建议。</translation>
    </message>
    <message>
        <source>%1 has no features to learn proposals for.</source>
        <translation>%1 没有可用于学习建议的特征。</translation>
    </message>
    <message>
        <source>The project has no curated take to learn from yet (a take with confirmed cuts and at least %1 labelled clips); %2 uses the change-point detector.</source>
        <translation>项目中还没有可供学习的已整理运动序列（有已确认分割点且至少有 %1 个已标注运动片段的运动序列）；%2 使用变点检测器。</translation>
    </message>
    <message>
        <source>Learning from this project was cancelled; the takes keep the proposals they had.</source>
        <translation>已取消从本项目学习；各运动序列保留原有的建议。</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message numerus="yes">
        <source>Proposed cuts and labels for %n take(s), learned from %1.</source>
        <translation>
            <numerusform>已为 %n 个运动序列给出从 %1学习到的分割点和标签。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n curated take(s)</source>
        <translation>
            <numerusform>%n 个已整理运动序列</numerusform>
        </translation>
    </message>
    <message>
        <source>Automatic detector: %1</source>
        <translation>自动检测器：%1</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <comment>two sentences of the status bar, one after the other</comment>
        <translation>%1%2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>、</translation>
    </message>
    <message numerus="yes">
        <source>%1 and %n more</source>
        <translation>
            <numerusform>%1 以及另外 %n 个</numerusform>
        </translation>
    </message>
    <message>
        <source>No curated take is of the performer of %1: the labels come from other people&apos;s takes, check them.</source>
        <translation>已整理的运动序列中没有 %1 的表演者：标签来自其他人的运动序列，请检查。</translation>
    </message>
</context>
<context>
    <name>mocapcut::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation>播放(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>Player</source>
        <translation>播放器</translation>
    </message>
    <message>
        <source>Signal</source>
        <translation>特征信号</translation>
    </message>
    <message>
        <source>Clips</source>
        <translation>运动片段</translation>
    </message>
    <message>
        <source>Takes</source>
        <translation>运动序列</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>分割点检测</translation>
    </message>
    <message>
        <source>History</source>
        <translation>历史记录</translation>
    </message>
    <message>
        <source>&lt;opened take&gt;</source>
        <translation>&lt;打开的运动序列&gt;</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>%1[*] – %2 – MocapCut</source>
        <translation>%1[*] – %2 – MocapCut</translation>
    </message>
    <message>
        <source>%1[*] – MocapCut</source>
        <translation>%1[*] – MocapCut</translation>
    </message>
    <message>
        <source>No take</source>
        <translation>无运动序列</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Clip %1 of %2</source>
        <translation>运动片段 %1 / %2</translation>
    </message>
    <message>
        <source>Clip %1 of %2: %3</source>
        <translation>运动片段 %1 / %2：%3</translation>
    </message>
    <message>
        <source>Ground Truth</source>
        <translation>真值标注</translation>
    </message>
    <message>
        <source>Similar Motions</source>
        <translation>相似运动</translation>
    </message>
    <message>
        <source>Find Similar Motions</source>
        <translation>查找相似运动</translation>
    </message>
    <message>
        <source>The 3D view is not available: %1.

The signal chart, the clips and playback work as usual.</source>
        <translation>三维视图不可用：%1。

特征信号图、运动片段和播放功能照常可用。</translation>
    </message>
    <message>
        <source>Marked a cut at frame %1</source>
        <translation>已在第 %1 帧标记分割点</translation>
    </message>
    <message>
        <source>Frame %1 of %2</source>
        <translation>第 %1 帧，共 %2 帧</translation>
    </message>
    <message>
        <source>%1 (read-only)</source>
        <comment>window title: a project another window has open</comment>
        <translation>%1（只读）</translation>
    </message>
    <message>
        <source>&amp;Take</source>
        <translation>运动序列(&amp;T)</translation>
    </message>
    <message>
        <source>P&amp;anels</source>
        <translation>面板(&amp;A)</translation>
    </message>
    <message>
        <source>Selected: cut %1 of %2 at frame %3 (confirmed)</source>
        <translation>已选：第 %1 个分割点（共 %2 个），位于第 %3 帧（已确认）</translation>
    </message>
    <message>
        <source>Selected: cut %1 of %2 at frame %3 (candidate)</source>
        <translation>已选：第 %1 个分割点（共 %2 个），位于第 %3 帧（候选）</translation>
    </message>
    <message>
        <source>&amp;Clip</source>
        <translation>运动片段(&amp;C)</translation>
    </message>
    <message>
        <source>Find Clips by &amp;Label…</source>
        <translation>按标签查找片段(&amp;L)…</translation>
    </message>
    <message>
        <source>List every clip of the project with a label, across all takes: show, play or export them</source>
        <translation>列出项目所有运动序列中带某个标签的片段：显示、播放或导出它们</translation>
    </message>
    <message>
        <source>No take is left to review: every take is curated or its file is missing.</source>
        <translation>没有待审核的运动序列：每个运动序列都已整理或其文件缺失。</translation>
    </message>
    <message>
        <source>No take the filter shows is left to review.</source>
        <translation>筛选出的运动序列中没有待审核的。</translation>
    </message>
</context>
<context>
    <name>mocapcut::MainWindowActions</name>
    <message>
        <source>&amp;New Project</source>
        <translation>新建项目(&amp;N)</translation>
    </message>
    <message>
        <source>Start an empty project</source>
        <translation>新建一个空项目</translation>
    </message>
    <message>
        <source>&amp;Open Take(s)…</source>
        <translation>打开运动序列(&amp;O)…</translation>
    </message>
    <message>
        <source>Add BVH or ASF/AMC takes to the project</source>
        <translation>将 BVH 或 ASF/AMC 运动序列添加到项目</translation>
    </message>
    <message>
        <source>Open &amp;Project…</source>
        <translation>打开项目(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Export Clips…</source>
        <translation>导出运动片段(&amp;E)…</translation>
    </message>
    <message>
        <source>Export Se&amp;lected Clip…</source>
        <translation>导出所选运动片段(&amp;L)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Previous Cut</source>
        <translation>上一个分割点(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Next Cut</source>
        <translation>下一个分割点(&amp;N)</translation>
    </message>
    <message>
        <source>Pre&amp;ferences…</source>
        <translation>首选项(&amp;F)…</translation>
    </message>
    <message>
        <source>Rese&amp;t Layout</source>
        <translation>重置布局(&amp;T)</translation>
    </message>
    <message>
        <source>Frame S&amp;keleton</source>
        <translation>显示整个骨架(&amp;K)</translation>
    </message>
    <message>
        <source>&amp;About MocapCut</source>
        <translation>关于 MocapCut(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>关于 Qt(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Clear Recent Files</source>
        <translation>清除最近打开的文件(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>重做 %1(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>撤销 %1(&amp;U)</translation>
    </message>
    <message>
        <source>Import &amp;Ground Truth…</source>
        <translation>导入真值标注(&amp;G)…</translation>
    </message>
    <message>
        <source>Read the true cuts of the current take from a JSON file and score the cuts against them</source>
        <translation>从 JSON 文件读取当前运动序列的真值分割点，并据此为分割点评分</translation>
    </message>
    <message>
        <source>Forget Ground &amp;Truth</source>
        <translation>清除真值标注(&amp;T)</translation>
    </message>
    <message>
        <source>Show &amp;Ground Truth</source>
        <translation>显示真值标注(&amp;G)</translation>
    </message>
    <message>
        <source>&amp;Mark Cut While Watching</source>
        <translation>边看边标记分割点(&amp;M)</translation>
    </message>
    <message>
        <source>Press M while the take plays: a confirmed cut where you saw the change (the reaction time before, see Preferences), snapped to a detected change when Snap is on</source>
        <translation>播放时按 M：在你看到变化的位置（提前一个反应时间，见首选项）放置一个已确认的分割点；开启吸附时吸附到检测到的变化处</translation>
    </message>
    <message>
        <source>&amp;Bone Mapping…</source>
        <translation>骨骼映射(&amp;B)…</translation>
    </message>
    <message>
        <source>Choose the joints of the 8 limb bones and the spine axis the feature is measured on</source>
        <translation>选择测量特征所用的 8 根肢体骨骼和脊柱轴的关节</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message>
        <source>&amp;Locate Source File…</source>
        <translation>定位源文件(&amp;L)…</translation>
    </message>
    <message>
        <source>Point a take whose file moved or changed to the file it should use; cuts and labels are kept</source>
        <translation>为文件已移动或已更改的运动序列指定应使用的文件；分割点和标签保持不变</translation>
    </message>
    <message>
        <source>Write the selected clip (or the one under the playhead) as a BVH file</source>
        <translation>将所选运动片段（或播放头所在的片段）写为 BVH 文件</translation>
    </message>
    <message>
        <source>Export All Ta&amp;kes…</source>
        <translation>导出全部运动序列(&amp;K)…</translation>
    </message>
    <message>
        <source>Write every clip of every take in the project that is not excluded, with one manifest</source>
        <translation>将项目中每个运动序列的未排除片段全部写出，并附一份清单</translation>
    </message>
    <message>
        <source>How the Pr&amp;oposals Did…</source>
        <translation>提议的表现(&amp;O)…</translation>
    </message>
    <message>
        <source>Per take and pooled: how far the detectors&apos; proposals were from the takes you curated</source>
        <translation>逐个运动序列及合并统计：检测器的提议与你整理的结果相差多远</translation>
    </message>
    <message>
        <source>Write every clip that is not excluded as BVH, glTF or FBX files</source>
        <translation>将所有未排除的运动片段写为 BVH、glTF 或 FBX 文件</translation>
    </message>
    <message>
        <source>Ne&amp;xt Take to Review</source>
        <translation>下一个待审核的运动序列(&amp;X)</translation>
    </message>
    <message>
        <source>Go to the next take that is not curated, least confident proposal first (among the takes the filter shows)</source>
        <translation>转到下一个尚未整理的运动序列，提议置信度最低的优先（在筛选出的运动序列中）</translation>
    </message>
    <message>
        <source>&amp;Insert Cut at Playhead</source>
        <translation>在播放头处插入分割点(&amp;I)</translation>
    </message>
    <message>
        <source>&amp;Delete Selected Cut</source>
        <translation>删除所选分割点(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Confirm Selected Cut</source>
        <translation>确认所选分割点(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Close Project</source>
        <translation>关闭项目(&amp;C)</translation>
    </message>
    <message>
        <source>Close the project (asking to save its changes) and leave the window empty</source>
        <translation>关闭项目（有更改时先询问是否保存），窗口回到空白状态</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>用户指南(&amp;U)</translation>
    </message>
    <message>
        <source>Read the user guide: every panel, gesture and shortcut, and the command-line tool</source>
        <translation>阅读用户指南：每个面板、手势和快捷键，以及命令行工具</translation>
    </message>
</context>
<context>
    <name>mocapcut::MakeLoopController</name>
    <message>
        <source>Make &amp;Loop…</source>
        <translation>制作循环(&amp;L)…</translation>
    </message>
    <message>
        <source>Trim the clip to the whole cycles whose last frame flows best into the first, for a seamless loop</source>
        <translation>把运动片段裁剪为最后一帧与第一帧衔接最好的整数个周期，得到无缝循环</translation>
    </message>
    <message>
        <source>Clip %1 now loops over frames %2-%3.</source>
        <translation>运动片段 %1 现在循环播放第 %2-%3 帧。</translation>
    </message>
</context>
<context>
    <name>mocapcut::MakeLoopDialog</name>
    <message>
        <source>Make Loop</source>
        <translation>制作循环</translation>
    </message>
    <message>
        <source>Clip %1 (frames %2-%3%4): the whole cycles whose last frame flows best into the first. The chart shows the range and the player loops it.</source>
        <translation>运动片段 %1（第 %2-%3 帧%4）：最后一帧与第一帧衔接最好的整数个周期。信号图显示该范围，播放器循环播放它。</translation>
    </message>
    <message>
        <source>, %1</source>
        <translation>，%1</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>Whole cycles in the loop; Automatic takes the longest loop whose seam is nearly the smoothest</source>
        <translation>循环中的整周期数；“自动”选取接缝接近最平滑的循环中最长的一个</translation>
    </message>
    <message>
        <source>&amp;Cycles:</source>
        <translation>周期数(&amp;C)：</translation>
    </message>
    <message>
        <source>&amp;Make Loop</source>
        <translation>制作循环(&amp;M)</translation>
    </message>
    <message numerus="yes">
        <source>Loop: frames %1-%2 (%3 s, %n cycle(s)).</source>
        <translation>
            <numerusform>循环：第 %1-%2 帧（%3 秒，%n 个周期）。</numerusform>
        </translation>
    </message>
    <message>
        <source>Seam jump: %1x the clip&apos;s median frame-to-frame change (the clip as cut: %2x).</source>
        <translation>接缝跳变：该运动片段帧间变化中位数的 %1 倍（按原样分割的运动片段：%2 倍）。</translation>
    </message>
    <message>
        <source>Cycles</source>
        <translation>周期数</translation>
    </message>
    <message>
        <source>Length (s)</source>
        <translation>时长（秒）</translation>
    </message>
    <message>
        <source>Seam cost</source>
        <translation>接缝代价</translation>
    </message>
    <message>
        <source>What the search minimises: how the motion over a short window either side of the seam differs, in the clip&apos;s median frame-to-frame steps (lower is smoother). Automatic takes the longest loop within one step of the smoothest.</source>
        <translation>搜索所最小化的量：接缝两侧短时间窗内的运动差异，以该片段逐帧变化的中位步长为单位（越低越平滑）。“自动”选择与最平滑者相差不超过一个步长的最长循环。</translation>
    </message>
</context>
<context>
    <name>mocapcut::MissingSourceNotice</name>
    <message>
        <source>Locate Source File…</source>
        <translation>定位源文件…</translation>
    </message>
    <message>
        <source>Source file not found</source>
        <translation>找不到源文件</translation>
    </message>
    <message>
        <source>%1 was read from %2, which is not there any more.
Take ▸ Locate Source File… points the take at the file where it is now; its cuts and labels are kept.</source>
        <translation>运动序列 %1 读取自 %2，但该文件已不在那里。
“运动序列 ▸ 定位源文件…”可将运动序列指向文件现在的位置；分割点和标签都会保留。</translation>
    </message>
</context>
<context>
    <name>mocapcut::MotionDocument</name>
    <message>
        <source>No cuts selected.</source>
        <translation>未选择分割点。</translation>
    </message>
    <message>
        <source>The selected cuts are already confirmed.</source>
        <translation>所选分割点已经确认。</translation>
    </message>
    <message>
        <source>The selected cuts are already candidates.</source>
        <translation>所选分割点已经是候选分割点。</translation>
    </message>
    <message>
        <source>Clip %1 already has this label.</source>
        <translation>运动片段 %1 已经是这个标签。</translation>
    </message>
    <message>
        <source>Clip %1 is already excluded.</source>
        <translation>运动片段 %1 已被排除。</translation>
    </message>
    <message>
        <source>Clip %1 is already included.</source>
        <translation>运动片段 %1 已被包含。</translation>
    </message>
    <message>
        <source>There are no cuts between frames %1 and %2.</source>
        <translation>第 %1 帧到第 %2 帧之间没有分割点。</translation>
    </message>
    <message>
        <source>This take has no features to detect cuts on.</source>
        <translation>该运动序列没有可用于检测分割点的特征。</translation>
    </message>
    <message>
        <source>Unknown detection method “%1”.</source>
        <translation>未知的检测方法“%1”。</translation>
    </message>
    <message>
        <source>There is no detection result to apply.</source>
        <translation>没有可应用的检测结果。</translation>
    </message>
    <message>
        <source>The jump parameter must be between 0 and 1 (got %1).</source>
        <translation>信号跳变检测参数必须在 0 到 1 之间（当前为 %1）。</translation>
    </message>
    <message>
        <source>The cut-off frequency must be above 0 Hz (got %1).</source>
        <translation>截止频率必须大于 0 Hz（当前为 %1）。</translation>
    </message>
    <message>
        <source>The minimum gap must not be negative (got %1).</source>
        <translation>最小间隔不能为负数（当前为 %1）。</translation>
    </message>
    <message>
        <source>The detection parameters are unchanged.</source>
        <translation>检测参数没有变化。</translation>
    </message>
    <message>
        <source>Frame %1 holds no rejected candidate.</source>
        <translation>第 %1 帧没有被拒绝的候选分割点。</translation>
    </message>
    <message>
        <source>There is already a cut at frame %1.</source>
        <translation>第 %1 帧已经有分割点。</translation>
    </message>
    <message>
        <source>The take&apos;s motion is not loaded, so its bones cannot be mapped.</source>
        <translation>该运动序列的运动数据未加载，无法映射骨骼。</translation>
    </message>
    <message>
        <source>The bone map is unchanged.</source>
        <translation>骨骼映射未改变。</translation>
    </message>
    <message>
        <source>Clip %1 has no suggested label.</source>
        <translation>运动片段 %1 没有建议标签。</translation>
    </message>
    <message>
        <source>Clip %1 already has a label; a suggestion never replaces it.</source>
        <translation>运动片段 %1 已有标签；建议永远不会替换它。</translation>
    </message>
    <message>
        <source>No clip without a label has a suggested label.</source>
        <translation>没有哪个无标签的运动片段有建议标签。</translation>
    </message>
    <message>
        <source>Frames %1-%2 are not inside clip %3 (frames %4-%5).</source>
        <translation>第 %1-%2 帧不在运动片段 %3（第 %4-%5 帧）之内。</translation>
    </message>
    <message>
        <source>A loop needs at least two frames.</source>
        <translation>循环至少需要两帧。</translation>
    </message>
    <message>
        <source>Clip %1 already loops over these frames.</source>
        <translation>运动片段 %1 已经循环播放这些帧。</translation>
    </message>
    <message>
        <source>Clip %1 has no loop.</source>
        <translation>运动片段 %1 没有循环。</translation>
    </message>
    <message>
        <source>Clip %1 already has a label; its suggestion is not shown.</source>
        <translation>片段 %1 已有标签；它的建议不显示。</translation>
    </message>
</context>
<context>
    <name>mocapcut::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <source>&amp;Autosave every</source>
        <translation>自动保存间隔(&amp;A)</translation>
    </message>
    <message>
        <source> min</source>
        <translation> 分钟</translation>
    </message>
    <message>
        <source>off</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Autosave writes a separate recovery file; your project file is never overwritten</source>
        <translation>自动保存会写入单独的恢复文件，绝不会覆盖您的项目文件</translation>
    </message>
    <message>
        <source>&amp;Snap dragged cuts to extrema of the filtered signal</source>
        <translation>拖动分割点时吸附到滤波后信号的极值点(&amp;S)</translation>
    </message>
    <message>
        <source>About MocapCut</source>
        <translation>关于 MocapCut</translation>
    </message>
    <message>
        <source>&lt;h3&gt;MocapCut %1&lt;/h3&gt;&lt;p&gt;Build %4 (%5), compiled with %6.&lt;/p&gt;&lt;p&gt;Interactive segmentation of motion-capture takes, after Xiao, Zhuang &amp;amp; Wu, &lt;i&gt;Feature Visualization and Interactive Segmentation of 3D Human Motion&lt;/i&gt;, Journal of Software 19(8), 2008.&lt;/p&gt;&lt;p&gt;Built with Qt %2 (running on Qt %3), used under the GNU LGPL v3; Qt Charts under the GNU GPL v3; Eigen under the MPL 2.0.&lt;/p&gt;&lt;p&gt;The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;MocapCut %1&lt;/h3&gt;&lt;p&gt;构建版本 %4（%5），编译器 %6。&lt;/p&gt;&lt;p&gt;动作捕捉运动序列的交互式分割工具，方法源自肖俊、庄越挺、吴飞：&lt;i&gt;三维人体运动特征可视化与交互式运动分割&lt;/i&gt;，软件学报 19(8)，2008。&lt;/p&gt;&lt;p&gt;基于 Qt %2 构建（运行于 Qt %3），依据 GNU LGPL v3 使用；Qt Charts 依据 GNU GPL v3；Eigen 依据 MPL 2.0。&lt;/p&gt;&lt;p&gt;本项目使用的数据来自 mocap.cs.cmu.edu。该数据库由 NSF EIA-0196217 资助建立。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;Detector for new takes</source>
        <translation>新运动序列的检测器(&amp;D)</translation>
    </message>
    <message>
        <source>Proposes the cuts of a take you open; a project keeps the detector it was saved with</source>
        <translation>为打开的运动序列提出分割点；项目保留其保存时使用的检测器</translation>
    </message>
    <message>
        <source>&amp;Reaction time for M</source>
        <translation>按 M 的反应时间(&amp;R)</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>M while playing puts a cut this long before the moment you press it</source>
        <translation>播放时按 M，分割点放在按键时刻之前这么长的位置</translation>
    </message>
    <message>
        <source>&amp;Feature cache</source>
        <translation>特征缓存(&amp;F)</translation>
    </message>
    <message>
        <source>Next to the project file</source>
        <translation>项目文件旁边</translation>
    </message>
    <message>
        <source>In my cache folder</source>
        <translation>我的缓存文件夹</translation>
    </message>
    <message>
        <source>Where the bone angles of every take are kept, so that a large project opens, lists and searches without reading its takes. Takes without a cache are analysed once, in the background.</source>
        <translation>每个运动序列的骨骼夹角保存的位置，使大型项目无需读取运动序列即可打开、列出和检索。没有缓存的运动序列会在后台分析一次。</translation>
    </message>
    <message>
        <source>&amp;Motion kept in memory</source>
        <translation>内存中保留的运动数据(&amp;M)</translation>
    </message>
    <message>
        <source> MB</source>
        <translation> MB</translation>
    </message>
    <message>
        <source>The motion of the takes you looked at last stays in memory up to this much; older ones are read again when you show them</source>
        <translation>最近查看的运动序列的运动数据最多在内存中保留这么多；更早的会在再次显示时重新读取</translation>
    </message>
    <message>
        <source>In a project with a curated take (confirmed cuts and labelled clips), a take you add gets the cuts and suggested labels learned from it, and curating a take renews the proposals of the others</source>
        <translation>在含有已整理运动序列（已确认的分割点和带标签的运动片段）的项目中，新加入的运动序列会得到从中学到的分割点和建议标签；整理一个运动序列会更新其他运动序列的提议</translation>
    </message>
    <message>
        <source>&amp;Learn from curated takes</source>
        <translation>从已整理的运动序列学习(&amp;L)</translation>
    </message>
    <message>
        <source>New takes of a project arrive cut and labelled.</source>
        <translation>项目中新加入的运动序列自带分割点和标签。</translation>
    </message>
</context>
<context>
    <name>mocapcut::ProposalStatsDialog</name>
    <message>
        <source>%1 of %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>not curated yet</source>
        <translation>尚未整理</translation>
    </message>
    <message>
        <source>Pooled</source>
        <translation>合并</translation>
    </message>
    <message numerus="yes">
        <source>%n curated take(s)</source>
        <translation>
            <numerusform>%n 个已整理的运动序列</numerusform>
        </translation>
    </message>
    <message>
        <source>No take with a proposal is curated yet. A take counts once it has a confirmed cut and at least two labelled clips; then its proposal is compared with what you made of it.</source>
        <translation>还没有已整理的带提议的运动序列。运动序列有一个已确认的分割点和至少两个带标签的运动片段后即计入，其提议将与你整理的结果比较。</translation>
    </message>
    <message numerus="yes">
        <source>On %n curated take(s), the proposals needed %1 edits where cutting by hand takes %2 (kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); %8 of %9 proposed labels were accepted.</source>
        <translation>
            <numerusform>在 %n 个已整理的运动序列上，提议需要 %1 次编辑，而手工分割需要 %2 次（%4 个提议分割点保留了 %3 个，其中 %5 个被移动；删除 %6 个，插入 %7 个）；%9 个提议标签中接受了 %8 个。</numerusform>
        </translation>
    </message>
    <message>
        <source>Kept: a proposed cut within 0.5 s of a curated cut (nearest first, one to one); moved: kept but more than 0.1 s away; edits = deleted + inserted + moved; by hand = the curated cuts. A proposed label is accepted when the curated clip holding most of its frames has that label.</source>
        <translation>保留：与已整理分割点相距 0.5 秒以内的提议分割点（最近者优先，一一对应）；移动：保留但相距超过 0.1 秒；编辑 = 删除 + 插入 + 移动；手工 = 已整理的分割点数。若包含提议片段大部分帧的已整理运动片段带有相同标签，则该提议标签算作接受。</translation>
    </message>
    <message numerus="yes">
        <source>%n take(s) have no recorded proposal (added without detection, or saved by an older MocapCut).</source>
        <translation>
            <numerusform>%n 个运动序列没有记录的提议（添加时未检测，或由旧版 MocapCut 保存）。</numerusform>
        </translation>
    </message>
    <message>
        <source>How the Proposals Did</source>
        <translation>提议的表现</translation>
    </message>
    <message>
        <source>Take</source>
        <translation>运动序列</translation>
    </message>
    <message>
        <source>Detector</source>
        <translation>检测器</translation>
    </message>
    <message>
        <source>Proposed</source>
        <translation>提议</translation>
    </message>
    <message>
        <source>Curated</source>
        <translation>已整理</translation>
    </message>
    <message>
        <source>Kept</source>
        <translation>保留</translation>
    </message>
    <message>
        <source>Moved</source>
        <translation>移动</translation>
    </message>
    <message>
        <source>Deleted</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Inserted</source>
        <translation>插入</translation>
    </message>
    <message>
        <source>Edits</source>
        <translation>编辑</translation>
    </message>
    <message>
        <source>By hand</source>
        <translation>手工</translation>
    </message>
    <message>
        <source>Labels accepted</source>
        <translation>接受的标签</translation>
    </message>
    <message>
        <source>Automatic detector for added takes: %1</source>
        <translation>新增运动序列的自动检测器：%1</translation>
    </message>
    <message numerus="yes">
        <source>On %n curated take(s), the proposals needed %1 edits where cutting by hand takes %2 (kept %3 of %4 proposed cuts, %5 of them moved; %6 deleted, %7 inserted); no label was proposed.</source>
        <translation>
            <numerusform>在 %n 个已整理的运动序列上，提议需要 %1 次编辑，而手工分割需要 %2 次（%4 个提议分割点保留了 %3 个，其中 %5 个被移动；删除 %6 个，插入 %7 个）；没有提议标签。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Automatic detector for added takes: comparing the detectors on the %n curated take(s)…</source>
        <translation>
            <numerusform>新增运动序列的自动检测器：正在 %n 个已整理的运动序列上比较各检测器…</numerusform>
        </translation>
    </message>
    <message>
        <source>Automatic detector for added takes: not compared yet on the curated takes as they are now.</source>
        <translation>新增运动序列的自动检测器：尚未在当前已整理的运动序列上比较。</translation>
    </message>
</context>
<context>
    <name>mocapcut::ReviewBar</name>
    <message>
        <source>Reviewing %1 of %2</source>
        <translation>正在审阅第 %1 个，共 %2 个</translation>
    </message>
    <message>
        <source>confidence %1 %</source>
        <translation>置信度 %1%</translation>
    </message>
    <message>
        <source>How sure the detector was: the learned detector&apos;s confidence, or how far the evidence clears the detector&apos;s threshold. The review shows the least confident first.</source>
        <translation>检测方法有多确定：“从本项目学习”的置信度，或证据超过检测方法阈值的程度。审阅时置信度最低的在前。</translation>
    </message>
    <message>
        <source>A accept · R reject · N next · Esc end</source>
        <translation>A 接受 · R 拒绝 · N 下一个 · Esc 结束</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>接受</translation>
    </message>
    <message>
        <source>Confirm the cut, or accept the label, and go on (A)</source>
        <translation>确认分割点或接受标签，然后继续（A）</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>拒绝</translation>
    </message>
    <message>
        <source>Delete the cut, or dismiss the label, and go on (R)</source>
        <translation>删除分割点或忽略标签，然后继续（R）</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>下一个</translation>
    </message>
    <message>
        <source>Go on without deciding (N; Shift+N goes back)</source>
        <translation>不作决定，继续下一个（N；Shift+N 返回上一个）</translation>
    </message>
    <message>
        <source>End Review</source>
        <translation>结束审阅</translation>
    </message>
    <message>
        <source>Stop reviewing (Esc); what you decided stays</source>
        <translation>停止审阅（Esc）；已作的决定保留</translation>
    </message>
    <message>
        <source>A accept · R reject · %1/%2 nudge (Shift: 10 frames) · N next · Esc end</source>
        <translation>A 接受 · R 拒绝 · %1/%2 微调（Shift：10 帧） · N 下一个 · Esc 结束</translation>
    </message>
</context>
<context>
    <name>mocapcut::ReviewController</name>
    <message>
        <source>&amp;Review Proposals</source>
        <translation>审阅提议(&amp;R)</translation>
    </message>
    <message>
        <source>Step through the take&apos;s proposed cuts and labels, least confident first: A accepts, R rejects, the arrows nudge a cut, N goes on</source>
        <translation>逐个审阅运动序列的候选分割点和建议标签，置信度最低的在前：A 接受，R 拒绝，方向键微调分割点，N 继续</translation>
    </message>
    <message>
        <source>Nothing to review: the take has no proposed cut and no suggested label</source>
        <translation>没有需要审阅的内容：该运动序列没有候选分割点，也没有建议标签</translation>
    </message>
    <message numerus="yes">
        <source>Review ended: %1 accepted, %2 rejected, %3 nudged of %n proposal(s)</source>
        <translation>
            <numerusform>审阅结束：共 %n 个提议，接受 %1 个，拒绝 %2 个，微调 %3 个</numerusform>
        </translation>
    </message>
    <message>
        <source>Cut nudged to frame %1 (%2 s)</source>
        <translation>分割点已微调到第 %1 帧（%2 秒）</translation>
    </message>
    <message>
        <source>Proposed cut at frame %1 (%2 s)</source>
        <translation>第 %1 帧（%2 秒）处的候选分割点</translation>
    </message>
    <message>
        <source>Suggested label “%1” for clip %2 (frames %3–%4)</source>
        <translation>片段 %2（第 %3–%4 帧）的建议标签“%1”</translation>
    </message>
</context>
<context>
    <name>mocapcut::ShortcutsDialog</name>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>按键</translation>
    </message>
    <message>
        <source>What it does</source>
        <translation>作用</translation>
    </message>
    <message>
        <source>Where</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>窗口</translation>
    </message>
    <message>
        <source>Signal chart</source>
        <translation>信号图</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>三维视图</translation>
    </message>
    <message>
        <source>Click</source>
        <translation>单击</translation>
    </message>
    <message>
        <source>Select the cut under the mouse, or move the playhead</source>
        <translation>选中鼠标下的分割点，或移动播放头</translation>
    </message>
    <message>
        <source>Drag a cut</source>
        <translation>拖动分割点</translation>
    </message>
    <message>
        <source>Move it (snaps to extrema of the filtered signal; Shift: no snapping)</source>
        <translation>移动它（吸附到滤波信号的极值；按住 Shift：不吸附）</translation>
    </message>
    <message>
        <source>Double-click</source>
        <translation>双击</translation>
    </message>
    <message>
        <source>Insert a cut</source>
        <translation>插入分割点</translation>
    </message>
    <message>
        <source>Shift+drag</source>
        <translation>Shift+拖动</translation>
    </message>
    <message>
        <source>Select a frame range</source>
        <translation>选择帧范围</translation>
    </message>
    <message>
        <source>Drag the background</source>
        <translation>拖动背景</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>平移</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>滚轮</translation>
    </message>
    <message>
        <source>Zoom around the mouse</source>
        <translation>以鼠标为中心缩放</translation>
    </message>
    <message>
        <source>Shift+Wheel</source>
        <translation>Shift+滚轮</translation>
    </message>
    <message>
        <source>Cancel a drag (the cut goes back), or clear the selection</source>
        <translation>取消拖动（分割点回到原处），或清除选择</translation>
    </message>
    <message>
        <source>Zoom in, out around the playhead</source>
        <translation>以播放头为中心放大、缩小</translation>
    </message>
    <message>
        <source>Show the whole take</source>
        <translation>显示整个运动序列</translation>
    </message>
    <message>
        <source>Drag</source>
        <translation>拖动</translation>
    </message>
    <message>
        <source>Orbit</source>
        <translation>环绕</translation>
    </message>
    <message>
        <source>Shift+drag, middle drag</source>
        <translation>Shift+拖动、中键拖动</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>缩放</translation>
    </message>
    <message>
        <source>Frame the skeleton</source>
        <translation>使骨架充满视图</translation>
    </message>
    <message>
        <source>Reviewing proposals</source>
        <translation>审阅提议</translation>
    </message>
    <message>
        <source>Accept the proposal (confirm the cut, accept the label) and go on</source>
        <translation>接受当前提议（确认分割点、接受标签）并继续</translation>
    </message>
    <message>
        <source>Reject the proposal (delete the cut, dismiss the label) and go on</source>
        <translation>拒绝当前提议（删除分割点、忽略标签）并继续</translation>
    </message>
    <message>
        <source>Nudge the cut by a frame</source>
        <translation>把分割点微调一帧</translation>
    </message>
    <message>
        <source>Nudge the cut by 10 frames</source>
        <translation>把分割点微调 10 帧</translation>
    </message>
    <message>
        <source>Go on to the next proposal without deciding</source>
        <translation>不作决定，继续下一个提议</translation>
    </message>
    <message>
        <source>Go back to the previous proposal</source>
        <translation>返回上一个提议</translation>
    </message>
    <message>
        <source>End the review</source>
        <translation>结束审阅</translation>
    </message>
</context>
<context>
    <name>mocapcut::SignalChart</name>
    <message>
        <source>Q</source>
        <translation>Q</translation>
    </message>
    <message>
        <source>Q filtered</source>
        <translation>Q（已滤波）</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>rad</translation>
    </message>
    <message>
        <source>&amp;Fit All</source>
        <translation>全部显示(&amp;F)</translation>
    </message>
    <message>
        <source>Show the whole take (F)</source>
        <translation>显示整个运动序列（F）</translation>
    </message>
    <message>
        <source>&amp;Bone Angles</source>
        <translation>骨骼夹角(&amp;B)</translation>
    </message>
    <message>
        <source>Show the 8 bone-angle curves in their skeleton colours</source>
        <translation>以骨架中对应的颜色显示 8 条骨骼夹角曲线</translation>
    </message>
    <message>
        <source>&amp;Raw Signal</source>
        <translation>原始信号(&amp;R)</translation>
    </message>
    <message>
        <source>Show the unfiltered feature signal Q</source>
        <translation>显示未经滤波的特征信号 Q</translation>
    </message>
    <message>
        <source>&amp;Snap to Extrema</source>
        <translation>吸附到极值点(&amp;S)</translation>
    </message>
    <message>
        <source>Dragged cuts snap to extrema of the filtered signal (hold Shift to move freely)</source>
        <translation>拖动的分割点会吸附到滤波后信号的极值点（按住 Shift 可自由移动）</translation>
    </message>
    <message>
        <source>Select a cut first (click its line)</source>
        <translation>请先选择一个分割点（单击其竖线）</translation>
    </message>
    <message>
        <source>&amp;Delete Cut</source>
        <translation>删除分割点(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Confirm Cut</source>
        <translation>确认分割点(&amp;C)</translation>
    </message>
    <message>
        <source>Make &amp;Candidate</source>
        <translation>设为候选(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Insert Cut Here</source>
        <translation>在此插入分割点(&amp;I)</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>Selected frames %1–%2 (%3 s)</source>
        <translation>已选择第 %1–%2 帧（%3 秒）</translation>
    </message>
    <message>
        <source>Find &amp;Similar Motions (Frames %1–%2)</source>
        <translation>查找相似运动（第 %1–%2 帧）(&amp;S)</translation>
    </message>
    <message>
        <source>Show Re&amp;jected Cuts</source>
        <translation>显示被拒绝的分割点(&amp;J)</translation>
    </message>
    <message>
        <source>Mark where you deleted or dragged away a proposed cut; right-click a mark to restore the cut</source>
        <translation>标出你删除或拖走的候选分割点的位置；右键单击标记可恢复该分割点</translation>
    </message>
    <message>
        <source>Your cut: a new clip starts here
frame %1, %2 s</source>
        <translation>你的分割点：新片段从这里开始
第 %1 帧，%2 秒</translation>
    </message>
    <message>
        <source>the motion changes (%1× the threshold)</source>
        <translation>动作发生变化（阈值的 %1 倍）</translation>
    </message>
    <message>
        <source>the motion changes (%1× the required change)</source>
        <translation>动作发生变化（所需变化的 %1 倍）</translation>
    </message>
    <message>
        <source>the motion changes</source>
        <translation>动作发生变化</translation>
    </message>
    <message>
        <source>frame %1, %2 s; %3</source>
        <translation>第 %1 帧，%2 秒；%3</translation>
    </message>
    <message>
        <source>Confirmed cut, proposed because %1
%2</source>
        <translation>已确认的分割点，提出它的原因：%1
%2</translation>
    </message>
    <message>
        <source>Proposed here: %1
%2</source>
        <translation>在此提出：%1
%2</translation>
    </message>
    <message>
        <source>&amp;Restore Proposed Cut at Frame %1</source>
        <translation>恢复第 %1 帧的候选分割点(&amp;R)</translation>
    </message>
    <message>
        <source>the movement turns (a peak of the bone angles)</source>
        <translation>动作在这里转折（骨骼角度的峰值）</translation>
    </message>
    <message>
        <source>the movement turns (a low point of the bone angles)</source>
        <translation>动作在这里转折（骨骼角度的低谷）</translation>
    </message>
    <message>
        <source>%1 %2?</source>
        <comment>clip number and the label suggested for it</comment>
        <translation>%1 %2?</translation>
    </message>
    <message>
        <source>Open a take with File ▸ Open Take(s)… (%1), or drop a motion file or a project here.
Takes are read from BVH, ASF/AMC, FBX, glTF and Collada files.</source>
        <translation>通过“文件 ▸ 打开运动序列…”（%1）打开运动序列，或将运动文件或项目拖放到此处。
可读取 BVH、ASF/AMC、FBX、glTF 和 Collada 文件中的运动序列。</translation>
    </message>
</context>
<context>
    <name>mocapcut::SignalChartPanel</name>
    <message>
        <source>&lt;span style=&apos;color:#f2b13a&apos;&gt;┆&lt;/span&gt; candidate &amp;nbsp; &lt;span style=&apos;color:#eef0f3&apos;&gt;│&lt;/span&gt; confirmed &amp;nbsp; &lt;span style=&apos;color:#ff4f4f&apos;&gt;▼&lt;/span&gt; playhead &amp;nbsp;&amp;nbsp;</source>
        <translation>&lt;span style=&apos;color:#f2b13a&apos;&gt;┆&lt;/span&gt; 候选 &amp;nbsp; &lt;span style=&apos;color:#eef0f3&apos;&gt;│&lt;/span&gt; 已确认 &amp;nbsp; &lt;span style=&apos;color:#ff4f4f&apos;&gt;▼&lt;/span&gt; 播放头 &amp;nbsp;&amp;nbsp;</translation>
    </message>
    <message>
        <source>Drag a cut to move it (Shift: no snapping, Esc: cancel), double click to insert, %1 to delete, %2 to confirm, %3/%4 to jump between cuts; wheel zooms, dragging the background pans, Shift+dragging it selects a range (right click it to find similar motions)</source>
        <translation>拖动分割点可移动它（Shift：不吸附，Esc：取消），双击插入，%1 删除，%2 确认，%3/%4 在分割点之间跳转；滚轮缩放，拖动背景平移，按住 Shift 拖动背景选择范围（右键单击该范围可查找相似运动）</translation>
    </message>
</context>
<context>
    <name>mocapcut::SimilarityPanel</name>
    <message numerus="yes">
        <source>Searching %n take(s)…</source>
        <translation>
            <numerusform>正在检索 %n 个运动序列…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Searched %1 of %n take(s)…</source>
        <translation>
            <numerusform>已检索 %1 / %n 个运动序列…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Search cancelled; %n match(es) so far.</source>
        <translation>
            <numerusform>检索已取消；目前有 %n 个匹配结果。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n match(es).</source>
        <translation>
            <numerusform>%n 个匹配结果。</numerusform>
        </translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>距离</translation>
    </message>
    <message>
        <source>Take</source>
        <translation>运动序列</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>帧范围</translation>
    </message>
    <message>
        <source>Clip</source>
        <translation>运动片段</translation>
    </message>
    <message>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <source>Clip %1</source>
        <translation>运动片段 %1</translation>
    </message>
    <message>
        <source>Clip %1: %2</source>
        <translation>运动片段 %1：%2</translation>
    </message>
    <message numerus="yes">
        <source>Labelled %n clip(s) as &quot;%1&quot;; %2 match(es) did not cover a clip.</source>
        <translation>
            <numerusform>已将 %n 个运动片段的标签设为“%1”；%2 个匹配结果没有覆盖运动片段。</numerusform>
        </translation>
    </message>
    <message>
        <source>Comparing unlabelled clips with labelled ones…</source>
        <translation>正在将未加标签的运动片段与已加标签的进行比较…</translation>
    </message>
    <message>
        <source>Suggestions cancelled.</source>
        <translation>已取消标签建议。</translation>
    </message>
    <message numerus="yes">
        <source>%n suggestion(s); check the ones to accept.</source>
        <translation>
            <numerusform>%n 条建议；请勾选要接受的建议。</numerusform>
        </translation>
    </message>
    <message>
        <source>Suggested label</source>
        <translation>建议的标签</translation>
    </message>
    <message>
        <source>%1 (like %2, clip %3)</source>
        <translation>%1（类似 %2 的运动片段 %3）</translation>
    </message>
    <message numerus="yes">
        <source>Accepted %n suggested label(s).</source>
        <translation>
            <numerusform>已接受 %n 个建议的标签。</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a clip or a range, then press Find similar.</source>
        <translation>请选择一个运动片段或一个范围，然后单击“查找相似”。</translation>
    </message>
    <message>
        <source>Matches:</source>
        <translation>匹配结果：</translation>
    </message>
    <message>
        <source>Find similar</source>
        <translation>查找相似</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>标签</translation>
    </message>
    <message>
        <source>Label all matches</source>
        <translation>为全部匹配加标签</translation>
    </message>
    <message>
        <source>Suggest labels</source>
        <translation>建议标签</translation>
    </message>
    <message>
        <source>Accept checked</source>
        <translation>接受勾选的建议</translation>
    </message>
    <message numerus="yes">
        <source>%1–%2 (%n cycle(s))</source>
        <translation>
            <numerusform>%1–%2（%n 个周期）</numerusform>
        </translation>
    </message>
    <message>
        <source>Query: %1, frames %2–%3 (%4 s)</source>
        <translation>查询：%1，第 %2–%3 帧（%4 秒）</translation>
    </message>
    <message>
        <source>These matches are for %1, frames %2–%3; press Find similar to search for the new selection.</source>
        <translation>这些匹配结果属于 %1 的第 %2–%3 帧；按“查找相似”可搜索新的选择。</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message numerus="yes">
        <source>Reading the feature cache: %1 of %n take(s)…</source>
        <translation>
            <numerusform>正在读取特征缓存：%1 / %n 个运动序列…</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>mocapcut::SkeletonView</name>
    <message>
        <source>Drag to orbit, middle-drag or Shift+drag to pan, wheel to zoom, double-click or F to frame the whole motion</source>
        <translation>拖动以环绕视图，中键拖动或 Shift+拖动以平移，滚轮缩放，双击或按 F 显示整个运动</translation>
    </message>
    <message>
        <source>OpenGL 3.3 is required, but only %1.%2 is available</source>
        <translation>需要 OpenGL 3.3，但当前只有 %1.%2</translation>
    </message>
    <message>
        <source>Could not build the skeleton shaders: %1</source>
        <translation>无法构建骨架着色器：%1</translation>
    </message>
    <message>
        <source>Frame all</source>
        <translation>全部显示</translation>
    </message>
    <message>
        <source>Fit the whole motion into the view</source>
        <translation>让整个运动充满视图</translation>
    </message>
    <message>
        <source>Follow root</source>
        <translation>跟随根关节</translation>
    </message>
    <message>
        <source>Keep the camera on the character as it moves</source>
        <translation>角色移动时让摄像机保持对准角色</translation>
    </message>
    <message>
        <source>Show ghosts</source>
        <translation>显示残影</translation>
    </message>
    <message>
        <source>Show faint poses just before and after the cut under the playhead</source>
        <translation>以淡色显示播放头所在分割点前后的姿态</translation>
    </message>
    <message>
        <source>Show grid</source>
        <translation>显示网格</translation>
    </message>
    <message>
        <source>Show the floor grid</source>
        <translation>显示地面网格</translation>
    </message>
</context>
<context>
    <name>mocapcut::TakeListModel</name>
    <message>
        <source>%1 *</source>
        <translation>%1 *</translation>
    </message>
    <message>
        <source>%1
%2</source>
        <translation>%1
%2</translation>
    </message>
    <message>
        <source>Take</source>
        <translation>运动序列</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>帧数</translation>
    </message>
    <message>
        <source>Clips</source>
        <translation>运动片段</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>%1 %</source>
        <comment>a proposal&apos;s confidence in percent</comment>
        <translation>%1%</translation>
    </message>
    <message>
        <source>%1
Labels: %2</source>
        <comment>tooltip of a take: its path, then its clip labels</comment>
        <translation>%1
标签：%2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>、</translation>
    </message>
    <message>
        <source>Curated: confirmed cuts and at least two labelled clips. Proposed: a detector&apos;s proposal awaits review. Missing or changed: the source file.</source>
        <translation>已整理：有已确认的分割点和至少两个带标签的运动片段。已提议：检测方法的提议等待审核。缺失或已更改：指源文件。</translation>
    </message>
    <message>
        <source>When someone last edited the take&apos;s cuts or labels.</source>
        <translation>最后一次编辑该运动序列的分割点或标签的时间。</translation>
    </message>
    <message>
        <source>Confidence</source>
        <translation>置信度</translation>
    </message>
    <message>
        <source>Edited</source>
        <translation>编辑时间</translation>
    </message>
    <message>
        <source>The least confident label the take&apos;s proposal suggested (0 % when it recognised nothing); empty once the take is curated.</source>
        <translation>该运动序列的提议中最不确定的标签的置信度（什么都没有识别出时为 0%）；运动序列整理完成后不再显示。</translation>
    </message>
</context>
<context>
    <name>mocapcut::TakesPanel</name>
    <message numerus="yes">
        <source>%1 of %Ln take(s) curated (%2 %)</source>
        <comment>the Takes panel&apos;s progress</comment>
        <translation>
            <numerusform>%Ln 个运动序列中已整理 %1 个（%2%）</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 · %2 shown</source>
        <comment>progress, then how many takes the filter shows</comment>
        <translation>%1 · 筛选出 %2 个</translation>
    </message>
    <message>
        <source>Filter: name, folder, label, or a state (curated, uncurated, proposed)</source>
        <translation>筛选：名称、文件夹、标签，或状态（已整理、未整理、已提议）</translation>
    </message>
    <message>
        <source>Every word must match: a take&apos;s name, its file&apos;s path or a clip label contains it, or it names the take&apos;s state (%1). &quot;Quoted words&quot; match as one text.</source>
        <translation>每个词语都须匹配：运动序列的名称、文件路径或某个运动片段标签包含该词语，或该词语是运动序列的状态（%1）。“用引号括起的词语”作为一段文字匹配。</translation>
    </message>
    <message>
        <source>, </source>
        <translation>、</translation>
    </message>
</context>
<context>
    <name>mocapcut::TransportBar</name>
    <message>
        <source>Previous Frame</source>
        <translation>上一帧</translation>
    </message>
    <message>
        <source>Next Frame</source>
        <translation>下一帧</translation>
    </message>
    <message>
        <source>Back 1 Second</source>
        <translation>后退 1 秒</translation>
    </message>
    <message>
        <source>Forward 1 Second</source>
        <translation>前进 1 秒</translation>
    </message>
    <message>
        <source>First Frame</source>
        <translation>第一帧</translation>
    </message>
    <message>
        <source>Last Frame</source>
        <translation>最后一帧</translation>
    </message>
    <message>
        <source>Loop Selected Clip</source>
        <translation>循环播放所选运动片段</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Playback speed, 0.1× to 4×</source>
        <translation>播放速度，0.1× 到 4×</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <source>Current frame, counted from 0 (type to jump)</source>
        <translation>当前帧，从 0 开始计数（输入帧号以跳转）</translation>
    </message>
    <message>
        <source>Frame</source>
        <comment>transport: before the current frame number</comment>
        <translation>帧</translation>
    </message>
    <message>
        <source>of %1</source>
        <comment>transport: after the current frame number; %1 = number of frames</comment>
        <translation>共 %1 帧</translation>
    </message>
    <message>
        <source>Previous frame (%1)</source>
        <translation>上一帧（%1）</translation>
    </message>
    <message>
        <source>Next frame (%1)</source>
        <translation>下一帧（%1）</translation>
    </message>
    <message>
        <source>Back one second (%1)</source>
        <translation>后退一秒（%1）</translation>
    </message>
    <message>
        <source>Forward one second (%1)</source>
        <translation>前进一秒（%1）</translation>
    </message>
    <message>
        <source>First frame (%1)</source>
        <translation>第一帧（%1）</translation>
    </message>
    <message>
        <source>Last frame (%1)</source>
        <translation>最后一帧（%1）</translation>
    </message>
    <message>
        <source>Loop the selected clip while playing (%1)</source>
        <translation>播放时循环所选运动片段（%1）</translation>
    </message>
    <message>
        <source>Pause (%1)</source>
        <translation>暂停（%1）</translation>
    </message>
    <message>
        <source>Play (%1)</source>
        <translation>播放（%1）</translation>
    </message>
</context>
<context>
    <name>mocapcut::UserGuideWindow</name>
    <message>
        <source>MocapCut User Guide</source>
        <translation>MocapCut 用户指南</translation>
    </message>
    <message>
        <source>The user guide is not installed here. It is USER-GUIDE.md in MocapCut&apos;s folder of documents (share/doc/mocapcut); looked in:
%1</source>
        <translation>此处未安装用户指南。它是 MocapCut 文档文件夹（share/doc/mocapcut）中的 USER-GUIDE.zh_CN.md；已查找：
%1</translation>
    </message>
</context>
</TS>
