<!-- Animations nested 80 deep: over the limit of 64 elements. -->
<Animdef>
<Animation Name="a0">
 <Animation Name="a1">
  <Animation Name="a2">
   <Animation Name="a3">
    <Animation Name="a4">
     <Animation Name="a5">
      <Animation Name="a6">
       <Animation Name="a7">
        <Animation Name="a8">
         <Animation Name="a9">
          <Animation Name="a10">
           <Animation Name="a11">
            <Animation Name="a12">
             <Animation Name="a13">
              <Animation Name="a14">
               <Animation Name="a15">
                <Animation Name="a16">
                 <Animation Name="a17">
                  <Animation Name="a18">
                   <Animation Name="a19">
<Animation Name="a20">
 <Animation Name="a21">
  <Animation Name="a22">
   <Animation Name="a23">
    <Animation Name="a24">
     <Animation Name="a25">
      <Animation Name="a26">
       <Animation Name="a27">
        <Animation Name="a28">
         <Animation Name="a29">
          <Animation Name="a30">
           <Animation Name="a31">
            <Animation Name="a32">
             <Animation Name="a33">
              <Animation Name="a34">
               <Animation Name="a35">
                <Animation Name="a36">
                 <Animation Name="a37">
                  <Animation Name="a38">
                   <Animation Name="a39">
<Animation Name="a40">
 <Animation Name="a41">
  <Animation Name="a42">
   <Animation Name="a43">
    <Animation Name="a44">
     <Animation Name="a45">
      <Animation Name="a46">
       <Animation Name="a47">
        <Animation Name="a48">
         <Animation Name="a49">
          <Animation Name="a50">
           <Animation Name="a51">
            <Animation Name="a52">
             <Animation Name="a53">
              <Animation Name="a54">
               <Animation Name="a55">
                <Animation Name="a56">
                 <Animation Name="a57">
                  <Animation Name="a58">
                   <Animation Name="a59">
<Animation Name="a60">
 <Animation Name="a61">
  <Animation Name="a62">
   <Animation Name="a63">
    <Animation Name="a64">
     <Animation Name="a65">
      <Animation Name="a66">
       <Animation Name="a67">
        <Animation Name="a68">
         <Animation Name="a69">
          <Animation Name="a70">
           <Animation Name="a71">
            <Animation Name="a72">
             <Animation Name="a73">
              <Animation Name="a74">
               <Animation Name="a75">
                <Animation Name="a76">
                 <Animation Name="a77">
                  <Animation Name="a78">
                   <Animation Name="a79">
                   </Animation>
                  </Animation>
                 </Animation>
                </Animation>
               </Animation>
              </Animation>
             </Animation>
            </Animation>
           </Animation>
          </Animation>
         </Animation>
        </Animation>
       </Animation>
      </Animation>
     </Animation>
    </Animation>
   </Animation>
  </Animation>
 </Animation>
</Animation>
                   </Animation>
                  </Animation>
                 </Animation>
                </Animation>
               </Animation>
              </Animation>
             </Animation>
            </Animation>
           </Animation>
          </Animation>
         </Animation>
        </Animation>
       </Animation>
      </Animation>
     </Animation>
    </Animation>
   </Animation>
  </Animation>
 </Animation>
</Animation>
                   </Animation>
                  </Animation>
                 </Animation>
                </Animation>
               </Animation>
              </Animation>
             </Animation>
            </Animation>
           </Animation>
          </Animation>
         </Animation>
        </Animation>
       </Animation>
      </Animation>
     </Animation>
    </Animation>
   </Animation>
  </Animation>
 </Animation>
</Animation>
                   </Animation>
                  </Animation>
                 </Animation>
                </Animation>
               </Animation>
              </Animation>
             </Animation>
            </Animation>
           </Animation>
          </Animation>
         </Animation>
        </Animation>
       </Animation>
      </Animation>
     </Animation>
    </Animation>
   </Animation>
  </Animation>
 </Animation>
</Animation>
</Animdef>
